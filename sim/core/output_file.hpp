// Output files that are whole or absent. A file is written to a temporary file in the same folder,
// synced and renamed over the target, so a reader (or a killed writer) never sees half a file, and
// a symlink at the target is replaced, never written through. A table that grows as a run goes
// (timeseries.csv) is appended a whole row at a time: a row the disk could not take is cut off
// again, so the file holds only complete rows. Every failure (full disk, a read-only folder, a
// directory where the file belongs) throws WriteError naming the file and the reason.
#pragma once

#include <stdexcept>
#include <string>

namespace pushbelt {

// Exit status of a command whose outputs could not be written once it had started writing them
// (an output folder unusable from the start is bad input, exit 2).
inline constexpr int exit_write_failed = 4;

class WriteError : public std::runtime_error {
 public:
  WriteError(const std::string& path, const std::string& reason)
      : std::runtime_error("cannot write " + path + ": " + reason), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Writes `text` to `path` through `path`'s folder: temporary file, fsync, rename, fsync of the
// folder. Throws WriteError; on failure `path` is unchanged and no temporary file stays.
void atomic_write_file(const std::string& path, const std::string& text);

// A file written as it grows, whole pieces at a time. open() replaces whatever is at `path` (a
// symlink is removed, not followed); append() writes its text whole or not at all.
class AppendFile {
 public:
  AppendFile() = default;
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  void open(const std::string& path);
  // Opens the file at `path` to go on appending after its first `keep` bytes (what a resumed run
  // had written when it was saved): the rest is cut off. Throws WriteError when the file is not a
  // regular file or is shorter than `keep`.
  void open_at(const std::string& path, long long keep);
  long long size() const { return size_; }
  // The pieces appended so far on the disk (fsync): before a checkpoint that counts them.
  void sync();
  bool is_open() const { return fd_ >= 0; }
  void append(const std::string& text);
  // fsync and close; throws WriteError when the data did not reach the disk.
  void close();
  const std::string& path() const { return path_; }

 private:
  int fd_ = -1;
  long long size_ = 0;
  std::string path_;
};

}  // namespace pushbelt
