#include <teleop/core/file_kind.hpp>

#include <sys/stat.h>

#include <type_traits>

namespace teleop::core {

static_assert(std::is_same_v<mode_t, unsigned int>, "file_kind takes st_mode as unsigned int");

const char* file_kind(unsigned int st_mode) noexcept {
  const mode_t mode = st_mode;
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "another kind of file";
}

}  // namespace teleop::core
