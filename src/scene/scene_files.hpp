// Reading the files a scene names (the scene, task files, URDFs, meshes) only when they are
// regular files of a bounded size: /dev/zero, a FIFO or a folder would otherwise be read for
// ever or block.
#pragma once

#include "centric/scene/scene_description.hpp"
#include "scene/scene_problems.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace centric::scene::detail {

/// Why `path` must not be read ("a character device, not a regular file (...)", "larger than the
/// limit of ...: 17000000 bytes", "a loop of symbolic links (...)"); nullopt when it may be, or
/// when it does not exist (its reader then says what it tried).
std::optional<std::string> file_refusal(const std::string& path, std::uintmax_t max_bytes);

/// The text of a regular file of at most `max_bytes` (read no further, should it grow), or
/// nullopt with `why` set (a refusal as above, or the system's reason: "No such file or directory").
std::optional<std::string> read_bounded_file(const std::string& path, std::uintmax_t max_bytes, std::string& why);

/// A problem for each URDF and mesh file of the scene that exists but must not be read, at
/// the key that names it.
void check_named_files(const SceneDescription& scene, Problems& problems);

}  // namespace centric::scene::detail
