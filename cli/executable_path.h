#pragma once
// Where the running loopscope binary is, so that what it ships with is found relative to it
// and never through the tree it was built from: the drawing module (cli/render_module.h),
// the assets (cli/assets.h) and the binary itself for the steps of `loopscope paper`.
//
// The layouts it serves: an installed prefix P (P/bin/loopscope, P/lib/loopscope/,
// P/share/loopscope/) and a build tree (build/cli/loopscope, its module beside it,
// build/share/loopscope a link the build makes to the source's assets/).

#include <string>

namespace loopscope {

// The running executable's path, symlinks resolved (/proc/self/exe); "" with *why set when
// the system will not say.
std::string executable_path(std::string* why);
// The folder holding it ("" with *why set, as above).
std::string executable_dir(std::string* why);
// The folder above `dir`: the prefix P of P/bin, the build tree of build/cli.
std::string parent_dir(const std::string& dir);

}  // namespace loopscope
