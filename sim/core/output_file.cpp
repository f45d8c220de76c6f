#include "sim/core/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace pushbelt {
namespace {

std::string reason(int err) { return std::strerror(err); }

// write(2) until all of `text` is out; false with errno set when the file took less.
bool write_all(int fd, const std::string& text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (n == 0) {
      errno = ENOSPC;
      return false;
    }
    p += n;
    left -= std::size_t(n);
  }
  return true;
}

std::string folder_of(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

// The folder's entry of a renamed file reaches the disk only with a sync of the folder.
void sync_folder(const std::string& path) {
  const int dfd = ::open(folder_of(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0) return;  // a folder we cannot open we could not have written either
  ::fsync(dfd);
  ::close(dfd);
}

// A target that is a directory (or another non-file that is not a symlink) cannot be replaced.
void check_replaceable(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return;  // absent: fine
  if (S_ISDIR(st.st_mode)) throw WriteError(path, "a directory is in the way");
  if (!S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode)) throw WriteError(path, "a device or special file is in the way");
}

}  // namespace

void atomic_write_file(const std::string& path, const std::string& text) {
  check_replaceable(path);
  const std::string name = std::filesystem::path(path).filename().string();
  const std::string tmp = (std::filesystem::path(folder_of(path)) / ("." + name + ".tmp." + std::to_string(::getpid()))).string();
  ::unlink(tmp.c_str());  // a leftover of a killed writer with our pid
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) throw WriteError(path, reason(errno));
  auto fail = [&](int err) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw WriteError(path, reason(err));
  };
  if (!write_all(fd, text)) fail(errno);
  if (::fsync(fd) != 0) fail(errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw WriteError(path, reason(err));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw WriteError(path, reason(err));
  }
  sync_folder(path);
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendFile::open(const std::string& path) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  path_ = path;
  size_ = 0;
  check_replaceable(path);
  if (::unlink(path.c_str()) != 0 && errno != ENOENT) throw WriteError(path, reason(errno));
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd_ < 0) throw WriteError(path, reason(errno));
}

void AppendFile::open_at(const std::string& path, long long keep) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  path_ = path;
  size_ = 0;
  const int fd = ::open(path.c_str(), O_WRONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) throw WriteError(path, reason(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw WriteError(path, "not a regular file");
  }
  if (st.st_size < keep) {
    ::close(fd);
    throw WriteError(path, std::to_string(st.st_size) + " bytes, shorter than the " + std::to_string(keep) + " it should keep");
  }
  if (::ftruncate(fd, keep) != 0 || ::lseek(fd, keep, SEEK_SET) != keep) {
    const int err = errno;
    ::close(fd);
    throw WriteError(path, reason(err));
  }
  fd_ = fd;
  size_ = keep;
}

void AppendFile::sync() {
  if (fd_ >= 0 && ::fsync(fd_) != 0) throw WriteError(path_, reason(errno));
}

void AppendFile::append(const std::string& text) {
  if (fd_ < 0) throw WriteError(path_, "not open");
  if (!write_all(fd_, text)) {
    const int err = errno;
    // Cut off the part of the piece that got in: the file keeps only whole pieces.
    if (::ftruncate(fd_, size_) == 0) ::lseek(fd_, size_, SEEK_SET);
    throw WriteError(path_, reason(err));
  }
  size_ += (long long)text.size();
}

void AppendFile::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    throw WriteError(path_, reason(err));
  }
  if (::close(fd) != 0) throw WriteError(path_, reason(errno));
  sync_folder(path_);
}

}  // namespace pushbelt
