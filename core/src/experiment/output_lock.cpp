#include "morphodev/experiment/output_lock.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>

#include "morphodev/errors.hpp"

namespace morphodev {

namespace {

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0) return "unknown-host";
  return name;
}

std::string read_holder(int fd) {
  std::string text;
  char buffer[512];
  ssize_t n = 0;
  off_t offset = 0;
  while ((n = ::pread(fd, buffer, sizeof(buffer), offset)) > 0 && text.size() < 4096) {
    text.append(buffer, static_cast<std::size_t>(n));
    offset += n;
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text;
}

/// Tries the lock without waiting; true when taken.
bool try_lock(int fd) {
  struct flock lock = {};
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;
  lock.l_start = 0;
  lock.l_len = 0;
  if (::fcntl(fd, F_OFD_SETLK, &lock) == 0) return true;
  if (errno == EACCES || errno == EAGAIN) return false;
  throw std::runtime_error(std::string("cannot lock the output folder (") + std::strerror(errno) +
                           ")");
}

}  // namespace

OutputLock::OutputLock(const std::filesystem::path& folder) : file_(folder / kFileName) {
  std::filesystem::create_directories(folder);
  // The holder removes the file when it ends; a file replaced between open and lock is
  // opened again, so two processes never hold locks on different files of the same name.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw std::runtime_error(file_.string() + ": cannot open the lock file (" +
                               std::strerror(errno) + ")");
    }
    if (!try_lock(fd)) {
      const std::string holder = read_holder(fd);
      ::close(fd);
      throw InputError(file_.string(), "",
                       "the output folder is in use by another morphodev run (" +
                           (holder.empty() ? std::string("holder unknown") : holder) +
                           "); wait for it to end, or use another --out");
    }
    struct stat opened = {};
    struct stat named = {};
    if (::fstat(fd, &opened) != 0 || ::stat(file_.c_str(), &named) != 0 ||
        opened.st_ino != named.st_ino || opened.st_dev != named.st_dev) {
      ::close(fd);
      continue;
    }
    stale_holder_ = read_holder(fd);
    const std::time_t now = std::time(nullptr);
    char when[64] = {};
    std::strftime(when, sizeof(when), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    const std::string me =
        "pid " + std::to_string(::getpid()) + " on host " + host_name() + " since " + when + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) < 0) {
      const int saved = errno;
      ::close(fd);
      throw std::runtime_error(file_.string() + ": cannot write the lock file (" +
                               std::strerror(saved) + ")");
    }
    fd_ = fd;
    return;
  }
  throw std::runtime_error(file_.string() + ": the lock file keeps being replaced");
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(file_.c_str());
  ::close(fd_);
}

}  // namespace morphodev
