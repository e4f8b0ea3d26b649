// Atomic file replacement for image writers: a uniquely named temporary file
// beside the target, written in full (short writes, a full disk and file size
// limits are errors), flushed, given ordinary permissions and renamed over the
// target; removed on destruction unless committed.
#pragma once

#include <cstddef>
#include <string>

namespace lucent {

class TempFile {
 public:
  // Creates the file; throws lucent::Error ("cannot write <target>: <reason>").
  explicit TempFile(const std::string& target);
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  // The temporary file's path; it ends with the target's extension.
  const std::string& path() const { return path_; }

  // Writes all of `data`, or throws (disk full, file size limit, I/O error).
  void write_all(const unsigned char* data, size_t size);

  // Lets another writer fill the file by name instead.
  void release_fd();

  // Flushes the file to disk, gives it ordinary permissions and renames it
  // over the target.
  void commit();

  [[noreturn]] void fail(const std::string& reason) const;

 private:
  std::string target_;
  std::string path_;
  int fd_ = -1;
};

}  // namespace lucent
