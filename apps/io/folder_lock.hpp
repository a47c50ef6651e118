#pragma once
// One run per output folder: an exclusive lock (flock) on DIR/.valvefsi.lock, held for the
// life of the object, with the holder's process id written in the file. Two runs writing one
// folder would interleave their histories; the second is refused instead. A lock left by a
// run that died is no lock: the kernel releases flock locks with their process.

#include <filesystem>
#include <stdexcept>

namespace valvefsi::io {

// The folder cannot hold this run: another run is writing it (the message names the folder
// and that run's process id), or it cannot be created or locked. Bad command-line input.
class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FolderLock {
 public:
  // Creates the folder if needed. Throws OutputFolderError if another process holds its lock
  // or the folder cannot be created or locked.
  explicit FolderLock(const std::filesystem::path& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace valvefsi::io
