// InputFileLog: see input_files.h.
#include "core/base/input_files.h"

#include <algorithm>

namespace lucent {

namespace {
thread_local InputFileLog* t_log = nullptr;
}  // namespace

InputFileLog::InputFileLog() : previous_(t_log) { t_log = this; }

InputFileLog::~InputFileLog() { t_log = previous_; }

void InputFileLog::add(const std::string& path) {
  if (std::find(files_.begin(), files_.end(), path) == files_.end()) files_.push_back(path);
}

void record_input_file(const std::string& path) {
  if (t_log) t_log->add(path);
}

std::vector<std::string> recorded_input_files() {
  std::vector<std::string> out;
  for (const InputFileLog* log = t_log; log; log = log->previous())
    out.insert(out.end(), log->files().begin(), log->files().end());
  return out;
}

}  // namespace lucent
