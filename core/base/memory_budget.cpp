// MemoryBudget: see memory_budget.h.
#include "core/base/memory_budget.h"

#include <sys/resource.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

namespace lucent {

namespace {

thread_local std::shared_ptr<MemoryBudget> t_budget;

[[noreturn]] void throw_over(uint64_t needed, uint64_t limit, const std::string& option,
                             const std::string& what, const SourceLoc& loc) {
  // With a location the error carries it (file:line:column: first, as every
  // scene error); the SDL diagnostics then show the source line.
  std::string message = "scene building needs about " + format_bytes(needed) +
                        (what.empty() ? "" : " (" + what + ")") + ", more than the memory budget of " +
                        format_bytes(limit) + " (" + option + ")";
  if (loc.known()) throw MemoryLimitError(loc, message);
  throw MemoryLimitError(message);
}

// The first number in a file, or 0 ("max" and unreadable files).
uint64_t read_number(const char* path) {
  std::ifstream in(path);
  std::string word;
  if (!(in >> word) || word.empty() || !std::isdigit(static_cast<unsigned char>(word[0]))) return 0;
  return std::strtoull(word.c_str(), nullptr, 10);
}

uint64_t mem_total() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  uint64_t kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit)
    if (key == "MemTotal:") return kib * 1024;
  return 0;
}

}  // namespace

MemoryBudget::MemoryBudget(uint64_t limit, std::string option)
    : limit_(limit), option_(std::move(option)) {}

void MemoryBudget::raise_peak(uint64_t now) {
  uint64_t p = peak_.load();
  while (now > p && !peak_.compare_exchange_weak(p, now)) {
  }
}

void MemoryBudget::charge(uint64_t bytes, const std::string& what, const SourceLoc& loc) {
  uint64_t before = used_.load();
  for (;;) {
    uint64_t after = bytes > std::numeric_limits<uint64_t>::max() - before
                         ? std::numeric_limits<uint64_t>::max()
                         : before + bytes;
    if (limit_ && after > limit_) throw_over(after, limit_, option_, what, loc);
    if (used_.compare_exchange_weak(before, after)) {
      raise_peak(after);
      return;
    }
  }
}

void MemoryBudget::check(uint64_t bytes, const std::string& what, const SourceLoc& loc) const {
  uint64_t before = used_.load();
  uint64_t after = bytes > std::numeric_limits<uint64_t>::max() - before
                       ? std::numeric_limits<uint64_t>::max()
                       : before + bytes;
  if (limit_ && after > limit_) throw_over(after, limit_, option_, what, loc);
}

bool MemoryBudget::try_charge(uint64_t bytes, bool keep_on_refusal) {
  uint64_t before = used_.load();
  for (;;) {
    uint64_t after = before + bytes;
    if (limit_ && (after > limit_ || after < before)) {
      uint64_t r = refused_.load();
      while (after > r && !refused_.compare_exchange_weak(r, after)) {
      }
      if (keep_on_refusal) used_.fetch_add(bytes);
      return false;
    }
    if (used_.compare_exchange_weak(before, after)) {
      raise_peak(after);
      return true;
    }
  }
}

void MemoryBudget::release(uint64_t bytes) {
  uint64_t before = used_.load();
  while (!used_.compare_exchange_weak(before, before > bytes ? before - bytes : 0)) {
  }
}

void MemoryBudget::check_refused(const std::string& what) const {
  uint64_t r = refused_.load();
  if (r) throw_over(r, limit_, option_, what, {});
}

MemoryBudgetScope::MemoryBudgetScope(std::shared_ptr<MemoryBudget> budget)
    : previous_(std::move(t_budget)) {
  t_budget = std::move(budget);
}

MemoryBudgetScope::~MemoryBudgetScope() { t_budget = std::move(previous_); }

const std::shared_ptr<MemoryBudget>& current_memory_budget() { return t_budget; }

void charge_memory(uint64_t bytes, const std::string& what, const SourceLoc& loc) {
  if (t_budget) t_budget->charge(bytes, what, loc);
}

void charge_memory(uint64_t count, uint64_t size, const std::string& what, const SourceLoc& loc) {
  if (!t_budget) return;
  uint64_t bytes = size && count > std::numeric_limits<uint64_t>::max() / size
                       ? std::numeric_limits<uint64_t>::max()
                       : count * size;
  t_budget->charge(bytes, what, loc);
}

void check_memory(uint64_t count, uint64_t size, const std::string& what, const SourceLoc& loc) {
  if (!t_budget) return;
  uint64_t bytes = size && count > std::numeric_limits<uint64_t>::max() / size
                       ? std::numeric_limits<uint64_t>::max()
                       : count * size;
  t_budget->check(bytes, what, loc);
}

uint64_t default_memory_limit(std::string* why) {
  uint64_t best = 0;
  std::string source;
  auto consider = [&](uint64_t v, const char* name) {
    if (v == 0 || v >= (uint64_t(1) << 60)) return;  // none set ("max", or v1's huge value)
    if (best == 0 || v < best) best = v, source = name;
  };
  consider(mem_total(), "physical memory (MemTotal in /proc/meminfo)");
  consider(read_number("/sys/fs/cgroup/memory.max"), "the cgroup limit /sys/fs/cgroup/memory.max");
  consider(read_number("/sys/fs/cgroup/memory/memory.limit_in_bytes"),
           "the cgroup limit /sys/fs/cgroup/memory/memory.limit_in_bytes");
  rlimit rl{};
  if (getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY)
    consider(uint64_t(rl.rlim_cur), "the address-space limit (ulimit -v)");
  if (why) *why = best ? "3/4 of " + format_bytes(best) + ", " + source : "no limit found";
  return best / 4 * 3;
}

uint64_t parse_memory_size(const std::string& text) {
  auto bad = [&]() -> uint64_t {
    throw Error("a memory size is a number of bytes with an optional unit K, M, G or T "
                "(binary: 4G = 4 GiB), not '" + text + "'");
  };
  size_t i = 0;
  while (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.')) ++i;
  if (i == 0) return bad();
  char* end = nullptr;
  std::string number = text.substr(0, i);
  double value = std::strtod(number.c_str(), &end);
  if (!end || *end != '\0' || !std::isfinite(value)) return bad();
  std::string unit;
  for (char c : text.substr(i)) unit += char(std::toupper(static_cast<unsigned char>(c)));
  double scale = 1.0;
  if (unit.empty() || unit == "B") scale = 1.0;
  else if (unit == "K" || unit == "KB" || unit == "KIB") scale = 1024.0;
  else if (unit == "M" || unit == "MB" || unit == "MIB") scale = 1024.0 * 1024.0;
  else if (unit == "G" || unit == "GB" || unit == "GIB") scale = 1024.0 * 1024.0 * 1024.0;
  else if (unit == "T" || unit == "TB" || unit == "TIB") scale = 1024.0 * 1024.0 * 1024.0 * 1024.0;
  else return bad();
  double bytes = value * scale;
  if (bytes < 1.0 || bytes > 9.0e18) return bad();
  return uint64_t(bytes);
}

std::string format_bytes(uint64_t bytes) {
  static const char* kUnits[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  if (bytes < 1024) return std::to_string(bytes) + " bytes";
  double v = double(bytes);
  int u = -1;
  while (v >= 1024.0 && u < 5) v /= 1024.0, ++u;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %s", v, kUnits[u]);
  return buf;
}

}  // namespace lucent
