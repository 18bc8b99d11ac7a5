#pragma once
// The loopscope command line as both halves of the program set it up: the binary (every
// command that draws nothing) and the drawing module (cli/render_module.h). Both parse the
// whole argv with the same description, version flag and exit codes, so a drawing command
// reads and fails exactly as if it were built into the binary.

#include <string>

#include <CLI/CLI.hpp>

namespace loopscope {

inline void describe_loopscope_app(CLI::App* app) {
  app->description("loopscope: routing loops in multi-agent vehicle rerouting");
  app->set_version_flag("--version", std::string("loopscope ") + LOOPSCOPE_VERSION);
  app->require_subcommand(1);
}

// Parses argv into `app`: -1 when a command is to run; otherwise the exit status after
// help or the version (0) or a usage message (2).
inline int parse_loopscope_args(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the usage message
    return 2;     // every usage error exits 2
  }
  return -1;
}

}  // namespace loopscope
