#pragma once

/// @file
/// One writer per output folder: an advisory lock held for a run's life.

#include <filesystem>
#include <string>

namespace morphodev {

/// An advisory lock on an output folder (an open-file-description lock on OUT/.morphodev.lock,
/// which records the holder's host and pid). The operating system drops the lock when the
/// holder dies, however it dies, so a lock file left by a killed run is detected as stale
/// and taken over. Works on local file systems and on NFS with lock support.
class OutputLock {
 public:
  /// The lock file's name inside the output folder.
  static constexpr const char* kFileName = ".morphodev.lock";

  /// Takes the lock on `folder` (created when missing), or refuses.
  /// @throws InputError naming the lock file and its holder (host, pid, start time) when
  /// another process holds it.
  explicit OutputLock(const std::filesystem::path& folder);
  /// Releases the lock and removes the lock file.
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  /// When the lock file was left by a process that no longer holds it: its description
  /// ("pid 123 on host h since ..."); empty otherwise.
  const std::string& stale_holder() const { return stale_holder_; }

 private:
  std::filesystem::path file_;
  int fd_ = -1;
  std::string stale_holder_;
};

}  // namespace morphodev
