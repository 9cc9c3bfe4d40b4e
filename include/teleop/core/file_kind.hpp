#pragma once
// What kind of file a stat() mode names, for the one-line refusals of the set-up files read and
// the outputs written ("is a FIFO, not a regular file"). The mode is stat()'s st_mode; the
// POSIX header stays in the source file, so core's headers need only the standard library.

namespace teleop::core {

/// "a directory", "a FIFO", "a character device", "a block device", "a socket", "a regular
/// file", else "another kind of file".
[[nodiscard]] const char* file_kind(unsigned int st_mode) noexcept;

}  // namespace teleop::core
