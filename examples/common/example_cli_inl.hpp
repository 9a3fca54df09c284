#pragma once
#include <cstdio>
#include <exception>

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped::examples {

template <typename Body>
int guarded_main(CLI::App& app, int argc, char** argv, Body body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s\n", app.get_name().c_str(), e.what());
    return 2;
  }
  try {
    return body();
  } catch (const DataError& e) {
    std::fprintf(stderr, "%s: %s\n", app.get_name().c_str(), e.what());
    return 2;
  }
}

}  // namespace soccerbiped::examples
