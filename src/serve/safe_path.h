// Names that requests send (models, run logs) resolve only inside the folders the server was
// told to serve: a name with "..", an absolute path, or one that reaches outside through a
// symbolic link finds nothing, exactly as a name that does not exist (404, SPEC section 5).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace holdfast::serve {

// `root`/`name`, with every symbolic link resolved, when it lies inside `root` (itself resolved);
// empty otherwise. It need not exist: callers check what they need (a file, a folder).
std::optional<std::filesystem::path> resolve_inside(const std::filesystem::path& root, const std::string& name);

// True when `path` (resolved) is `root` (resolved) or lies under it.
bool is_inside(const std::filesystem::path& root, const std::filesystem::path& path);

// Calls `visit` on every entry below `folder` down to `max_depth` folders deep, skipping what it
// may not read and stopping quietly on an error: a served folder is listed as far as it can be.
void for_each_below(const std::filesystem::path& folder, int max_depth,
                    const std::function<void(const std::filesystem::directory_entry&)>& visit);

}  // namespace holdfast::serve
