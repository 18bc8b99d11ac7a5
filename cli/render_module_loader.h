#pragma once
// Finding and loading the drawing module (cli/render_module.h) when a drawing command is
// given, and handing it the command line.

#include <string>
#include <vector>

namespace loopscope {

// Whether `word` (argv[1]) names a command of the drawing module.
bool is_draw_command(const char* word);

// Where the module is looked for, in order: $LOOPSCOPE_RENDER_MODULE alone when it is set
// and not empty; else beside the executable (`exe_dir`, a build tree: build/cli/) and in
// `exe_dir`/../lib/loopscope/ (an installed prefix: P/bin/loopscope, P/lib/loopscope/).
std::vector<std::string> render_module_candidates(const std::string& exe_dir);

// Loads the first candidate that exists (of the executable's folder, /proc/self/exe) and
// runs its entry point with argv; returns its exit status. When none exists, or it does not
// load, prints why (naming every path looked at) and returns 1.
int run_render_module(int argc, char** argv);

}  // namespace loopscope
