#pragma once
// Loading planner plugins (planning/plugin.hpp) into this process.

#include <filesystem>

namespace forage::io {

/// dlopens path and runs its entry point, which registers its planners. A path without a '/'
/// is searched as dlopen searches (LD_LIBRARY_PATH, the cache): give ./libmine.so for the
/// current directory. Loading the same file again does nothing. Throws InputError (field
/// "--plugin") naming path when it cannot be loaded, lacks the entry points, was built for
/// another forage or compiler (the two build strings are in the message), or registers a bad
/// or taken planner name.
void load_plugin(const std::filesystem::path& path);

}  // namespace forage::io
