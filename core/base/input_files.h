// The files a scene load reads (the scene, its includes, #fopen'd data,
// image maps, glTF buffers and images, INI files), recorded so that the
// command line can refuse to write an output over any of them. Readers call
// record_input_file(); an InputFileLog installed on the thread collects the
// paths (with none installed nothing is recorded).
#pragma once

#include <string>
#include <vector>

namespace lucent {

class InputFileLog {
 public:
  InputFileLog();
  ~InputFileLog();
  InputFileLog(const InputFileLog&) = delete;
  InputFileLog& operator=(const InputFileLog&) = delete;

  const std::vector<std::string>& files() const { return files_; }
  void add(const std::string& path);
  const InputFileLog* previous() const { return previous_; }

 private:
  InputFileLog* previous_;
  std::vector<std::string> files_;
};

// Adds `path` to the calling thread's innermost InputFileLog, if any.
void record_input_file(const std::string& path);

// Every path recorded in the thread's InputFileLogs (the innermost and those
// it is nested in).
std::vector<std::string> recorded_input_files();

}  // namespace lucent
