// A store of derived models (modal bases) shared through a thread-local hook: a study's cases reuse what an
// earlier case computed from equal inputs, each computed once.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace ff {

/// Exact keys of derived-model inputs: doubles as hex floats, integers, strings with their length.
class KeyWriter {
 public:
  void add(double v);
  void add(int v);
  void add(const std::string& s);
  void add(const std::vector<double>& v);
  [[nodiscard]] const std::string& text() const { return text_; }

 private:
  std::string text_;
};

/// Thread-safe store of immutable derived models by key (the key names what was derived and every input it
/// depends on). Each key is computed once: a second thread asking for it waits for the first; a computation
/// that throws leaves no entry (the next request computes again).
class DerivedStore {
 public:
  template <class T, class Compute>
  [[nodiscard]] std::shared_ptr<const T> get(const std::string& key, Compute&& compute) {
    const auto e = entry(key);
    bool computed_here = false;
    std::call_once(e->once, [&] {
      e->value = std::make_shared<const T>(compute());
      computed_here = true;
    });
    count(computed_here);
    return std::static_pointer_cast<const T>(e->value);
  }
  /// Models computed (misses) and requests answered with a model computed before (hits).
  [[nodiscard]] int computed() const;
  [[nodiscard]] int reused() const;

 private:
  struct Entry {
    std::once_flag once;
    std::shared_ptr<const void> value;
  };
  std::shared_ptr<Entry> entry(const std::string& key);
  void count(bool computed);
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<Entry>> entries_;
  int computed_ = 0;
  int reused_ = 0;
};

/// The store installed on this thread (ScopedDerivedStore), or nullptr: the analyses then compute every model.
[[nodiscard]] DerivedStore* current_derived_store();

/// While alive, `store` is this thread's current_derived_store() (nullptr: none); the previous one after.
class ScopedDerivedStore {
 public:
  explicit ScopedDerivedStore(DerivedStore* store);
  ScopedDerivedStore(const ScopedDerivedStore&) = delete;
  ScopedDerivedStore& operator=(const ScopedDerivedStore&) = delete;
  ~ScopedDerivedStore();

 private:
  DerivedStore* previous_;
};

/// compute() through the current store under `key`, or computed here when none is installed.
template <class T, class Compute>
[[nodiscard]] std::shared_ptr<const T> shared_derived(const std::string& key, Compute&& compute) {
  if (auto* s = current_derived_store()) return s->get<T>(key, std::forward<Compute>(compute));
  return std::make_shared<const T>(compute());
}

}  // namespace ff
