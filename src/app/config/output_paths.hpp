#pragma once
// Outputs never overwrite inputs: --log and --summary-json may name neither the config file, nor
// the URDF, nor each other, nor the file stdout or stderr already writes to. Paths that exist are
// compared by device and inode (a symlink, ./x, a/../x and a hard link are the same file); paths
// that do not exist yet by their normalised absolute form.

#include <teleop/app/config/command_line.hpp>
#include <teleop/app/config/config.hpp>

namespace teleop::app::detail {

/// Throws ConfigError (exit 2, one line) naming the output, the input it would overwrite and the
/// value; log_path is the resolved log.path ("" = none).
void check_output_paths(const CommandLine& cli, const LoadedConfig& config,
                        const std::string& log_path);

}  // namespace teleop::app::detail
