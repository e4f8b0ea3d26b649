// TempFile: see temp_file.h.
#include "core/image/temp_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/base/error.h"

namespace lucent {

namespace {

namespace fs = std::filesystem;

// The process umask, read without changing it (other threads may create files).
mode_t current_umask() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("Umask:", 0) == 0) return mode_t(std::strtoul(line.c_str() + 6, nullptr, 8));
  return 022;
}

}  // namespace

TempFile::TempFile(const std::string& target) : target_(target) {
  fs::path t(target);
  fs::path dir = t.parent_path();
  std::string ext = t.extension().string();
  std::string name(1, '.');
  name += t.filename().string();
  name += ".tmp-XXXXXX";
  name += ext;
  std::string templ = (dir.empty() ? fs::path(name) : dir / name).string();
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  fd_ = ::mkstemps(buf.data(), int(ext.size()));
  if (fd_ < 0) fail(std::strerror(errno));
  path_ = buf.data();
}

TempFile::~TempFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!path_.empty()) ::unlink(path_.c_str());
}

void TempFile::write_all(const unsigned char* data, size_t size) {
  while (size > 0) {
    ssize_t n = ::write(fd_, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(n < 0 ? std::strerror(errno) : "short write");
    data += n;
    size -= size_t(n);
  }
}

void TempFile::release_fd() {
  ::close(fd_);
  fd_ = -1;
}

void TempFile::commit() {
  if (fd_ < 0) fd_ = ::open(path_.c_str(), O_RDWR);
  if (fd_ < 0 || ::fsync(fd_) != 0) fail(std::strerror(errno));
  ::fchmod(fd_, 0666 & ~current_umask());
  int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0) fail(std::strerror(errno));
  if (::rename(path_.c_str(), target_.c_str()) != 0) fail(std::strerror(errno));
  path_.clear();
}

void TempFile::fail(const std::string& reason) const {
  throw Error("cannot write " + target_ + ": " + reason);
}

}  // namespace lucent
