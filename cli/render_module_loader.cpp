#include "cli/render_module_loader.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <string_view>

#include "cli/executable_path.h"
#include "cli/render_module.h"

namespace loopscope {

namespace {

int module_error(const char* command, const std::string& message) {
  std::cerr << "loopscope " << command << ": " << message << "\n";
  return 1;
}

}  // namespace

bool is_draw_command(const char* word) {
  for (const DrawingCommand& c : kDrawCommands) {
    if (std::string_view(word) == c.name) return true;
  }
  return false;
}

std::vector<std::string> render_module_candidates(const std::string& exe_dir) {
  if (const char* env = std::getenv("LOOPSCOPE_RENDER_MODULE"); env && *env) return {env};
  return {exe_dir + "/" + kRenderModuleFile,
          parent_dir(exe_dir) + "/lib/loopscope/" + kRenderModuleFile};
}

int run_render_module(int argc, char** argv) {
  const char* command = argv[1];
  std::string why;
  const std::string dir = executable_dir(&why);
  if (dir.empty() && !std::getenv("LOOPSCOPE_RENDER_MODULE")) {
    return module_error(command, "cannot find the drawing module: " + why);
  }
  const std::vector<std::string> candidates = render_module_candidates(dir);
  for (const std::string& path : candidates) {
    if (::access(path.c_str(), F_OK) != 0) continue;
    // Loaded for the rest of the process and never closed: the command runs inside it.
    void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!module) {
      const char* error = dlerror();
      return module_error(command, "cannot load the drawing module " + path + ": " +
                                       (error ? error : "unknown error"));
    }
    const auto entry = reinterpret_cast<RenderModuleEntry>(dlsym(module, kRenderModuleEntry));
    if (!entry) {
      return module_error(command, path + " is not loopscope's drawing module (it has no " +
                                       kRenderModuleEntry + ")");
    }
    return entry(argc, argv);
  }
  std::string looked;
  for (const std::string& path : candidates) looked += (looked.empty() ? "" : ", ") + path;
  return module_error(command, std::string("the drawing module ") + kRenderModuleFile +
                                   " is missing (looked for " + looked +
                                   "; LOOPSCOPE_RENDER_MODULE may name it)");
}

}  // namespace loopscope
