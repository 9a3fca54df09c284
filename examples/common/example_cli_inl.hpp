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
    return kExitBadInput;
  }
  // Every exception ends here, as a message and an exit status: a program of
  // the library never ends in std::terminate, whatever its input.
  const char* name = app.get_name().c_str();
  try {
    return body();
  } catch (const DataError& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s (please report this, with the command line)\n", name, e.what());
    return kExitInternalError;
  } catch (...) {
    std::fprintf(stderr, "%s: internal error: an unknown exception (please report this, with the command line)\n",
                 name);
    return kExitInternalError;
  }
}

}  // namespace soccerbiped::examples
