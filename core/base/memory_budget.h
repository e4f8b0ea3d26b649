// The memory budget for scene building (`lucent render --max-memory`, the C
// ABI's lucent_device_set_memory_limit): importers, image decoders, the scene
// builder and Embree's BVH charge what they are about to allocate, and a
// charge that would take the total over the limit throws MemoryLimitError
// with the size needed, what asked for it and where, before anything is
// allocated; so a scene too big for the machine stops with a message instead
// of an OOM kill.
//
// The budget in force is the calling thread's (MemoryBudgetScope installs
// one); code that runs with none installed charges nothing. Embree charges
// from its own threads through the pointer the accelerator keeps.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "core/base/error.h"

namespace lucent {

// Thrown when a charge would exceed the budget. The message reads: "scene
// building needs about 37.2 GiB (mesh 'x' at file:line), more than the memory
// budget of 18.0 GiB (--max-memory)".
class MemoryLimitError : public Error {
 public:
  using Error::Error;
};

class MemoryBudget {
 public:
  // `limit` in bytes (0: no limit); `option` names how to change it in
  // messages ("--max-memory").
  MemoryBudget(uint64_t limit, std::string option);

  // Adds `bytes` to what is in use, or throws MemoryLimitError naming `what`
  // (and `loc`, when known) if the total would exceed the limit.
  void charge(uint64_t bytes, const std::string& what, const SourceLoc& loc = {});
  // Throws as charge() would, but adds nothing: for sizes a file declares
  // before its data is read (the data is charged as it is built).
  void check(uint64_t bytes, const std::string& what, const SourceLoc& loc = {}) const;
  // Adds `bytes` when the total stays within the limit and says whether it did
  // (Embree's memory monitor: it must not throw); remembers the refusal so
  // that check_refused() can report it.
  // `keep_on_refusal`: add the bytes even when refusing (Embree's calls after
  // an allocation that has already happened).
  bool try_charge(uint64_t bytes, bool keep_on_refusal = false);
  void release(uint64_t bytes);
  // Throws MemoryLimitError for a refusal by try_charge (if any), naming `what`.
  void check_refused(const std::string& what) const;

  uint64_t used() const { return used_.load(); }
  uint64_t peak() const { return peak_.load(); }
  uint64_t limit() const { return limit_; }
  const std::string& option() const { return option_; }

 private:
  void raise_peak(uint64_t now);
  uint64_t limit_;
  std::string option_;
  std::atomic<uint64_t> used_{0};
  std::atomic<uint64_t> peak_{0};
  std::atomic<uint64_t> refused_{0};  // the total a refused try_charge asked for
};

// Installs `budget` as the calling thread's for its lifetime (restoring the
// one before on destruction).
class MemoryBudgetScope {
 public:
  explicit MemoryBudgetScope(std::shared_ptr<MemoryBudget> budget);
  ~MemoryBudgetScope();
  MemoryBudgetScope(const MemoryBudgetScope&) = delete;
  MemoryBudgetScope& operator=(const MemoryBudgetScope&) = delete;

 private:
  std::shared_ptr<MemoryBudget> previous_;
};

// The calling thread's budget (null: none).
const std::shared_ptr<MemoryBudget>& current_memory_budget();

// Charges the current budget, if any (see MemoryBudget::charge).
void charge_memory(uint64_t bytes, const std::string& what, const SourceLoc& loc = {});
// The same with a product of counts, so that huge declared counts cannot wrap
// around: `count` elements of `size` bytes.
void charge_memory(uint64_t count, uint64_t size, const std::string& what,
                   const SourceLoc& loc = {});
// MemoryBudget::check() on the current budget, with `count` elements of `size` bytes.
void check_memory(uint64_t count, uint64_t size, const std::string& what,
                  const SourceLoc& loc = {});

// The default limit: 3/4 of the smallest of physical memory (MemTotal), the
// cgroup limit (/sys/fs/cgroup/memory.max, cgroup v2, or v1's
// memory.limit_in_bytes) and the address-space rlimit; `why` (if not null)
// receives which of them it came from. 0 if none can be read.
uint64_t default_memory_limit(std::string* why = nullptr);

// "4G", "512M", "1.5GiB", "300k", "123456" (bytes) -> bytes (binary units:
// k = 1024). Throws Error on anything else.
uint64_t parse_memory_size(const std::string& text);

// "37.2 GiB", "512.0 MiB", "900 bytes".
std::string format_bytes(uint64_t bytes);

}  // namespace lucent
