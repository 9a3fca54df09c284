# soccerbiped_add_backend(<engine> <sources>...): the adapter library
# SoccerBiped::<engine> over the imported SoccerBiped::engine_<engine>, with its
# public header folder include/ and its own export set (a package component).
# Engine headers stay in the adapter's sources.
function(soccerbiped_add_backend engine)
  set(_t soccerbiped_${engine})
  add_library(${_t} ${ARGN})
  add_library(SoccerBiped::${engine} ALIAS ${_t})
  set_target_properties(${_t} PROPERTIES EXPORT_NAME ${engine} OUTPUT_NAME ${_t})
  target_include_directories(${_t} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${_t} PUBLIC SoccerBiped::core PRIVATE SoccerBiped::engine_${engine})
  target_compile_options(${_t} PRIVATE -Wall -Wextra)
  install(TARGETS ${_t} EXPORT SoccerBiped_${engine}Targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT SoccerBiped_${engine}Targets NAMESPACE SoccerBiped::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/SoccerBiped)
endfunction()
