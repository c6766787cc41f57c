// Derived-model store, its thread-local hook and exact keys (see derived_store.hpp).
#include "core/derived_store.hpp"

#include <fmt/format.h>

namespace ff {

void KeyWriter::add(double v) { text_ += fmt::format("{:a};", v); }
void KeyWriter::add(int v) { text_ += fmt::format("{};", v); }
void KeyWriter::add(const std::string& s) { text_ += fmt::format("{}:{};", s.size(), s); }
void KeyWriter::add(const std::vector<double>& v) {
  add(static_cast<int>(v.size()));
  for (double x : v) add(x);
}

std::shared_ptr<DerivedStore::Entry> DerivedStore::entry(const std::string& key) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& e = entries_[key];
  if (!e) e = std::make_shared<Entry>();
  return e;
}

void DerivedStore::count(bool computed) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++(computed ? computed_ : reused_);
}

int DerivedStore::computed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return computed_;
}

int DerivedStore::reused() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return reused_;
}

namespace {
thread_local DerivedStore* active_store = nullptr;
}  // namespace

DerivedStore* current_derived_store() { return active_store; }

ScopedDerivedStore::ScopedDerivedStore(DerivedStore* store) : previous_(active_store) { active_store = store; }

ScopedDerivedStore::~ScopedDerivedStore() { active_store = previous_; }

}  // namespace ff
