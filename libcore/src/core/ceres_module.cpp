// Loading libdmptk_ceres.so, the module of the parts that call Ceres Solver.
#include "ceres_module.hpp"

#include "dmptk/core/error.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace dmptk::detail {

namespace {

void* open_module(const std::string& path) {
  // RTLD_NODELETE: the dlclose below only drops the reference; the module and Ceres' own
  // state stay loaded, so later calls find them without loading again.
  return dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
}

}  // namespace

void* ceres_symbol(const char* name) {
  const std::string file = "libdmptk_ceres.so";
  void* handle = nullptr;
  Dl_info self;
  // Beside libdmptk.so (lib/), when this code is in it; in a tool that holds the static
  // libdmptk (bin/), in ../lib beside the tool (the build tree and the installed one). Then the
  // loader's search path (for a tool, its RUNPATH $ORIGIN/../lib).
  bool in_library = false;
  if (dladdr(reinterpret_cast<void*>(&ceres_symbol), &self) != 0 && self.dli_fname) {
    const std::string object = self.dli_fname;
    const auto slash = object.rfind('/');
    in_library =
        object.find("libdmptk", slash == std::string::npos ? 0 : slash) != std::string::npos;
    if (in_library && slash != std::string::npos)
      handle = open_module(object.substr(0, slash + 1) + file);
  }
  if (!handle && !in_library) {
    std::error_code error;
    const auto tool = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) handle = open_module((tool.parent_path() / "../lib" / file).string());
  }
  if (!handle) handle = open_module(file);
  if (!handle) {
    const char* why = dlerror();
    throw_data("", "cannot load " + file + ", the part of dmptk that calls Ceres Solver: " +
                       (why ? why : "unknown error"));
  }
  void* symbol = dlsym(handle, name);
  dlclose(handle);
  if (!symbol) throw_data("", file + " has no " + name + "; it does not match libdmptk.so");
  return symbol;
}

}  // namespace dmptk::detail
