// The derived-model store (core/derived_store.hpp): each key computed once, also under concurrent requests,
// hits and misses counted, a throwing computation leaves no entry, the thread-local hook scoped.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/derived_store.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using ff::DerivedStore;
using ff::ScopedDerivedStore;

TEST(DerivedStore, EachKeyIsComputedOnceAndCounted) {
  DerivedStore store;
  int calls = 0;
  const auto a1 = store.get<int>("a", [&] { return ++calls; });
  const auto a2 = store.get<int>("a", [&] { return ++calls; });
  const auto b = store.get<int>("b", [&] { return ++calls; });
  EXPECT_EQ(a1.get(), a2.get());  // the same object
  EXPECT_EQ(*a1, 1);
  EXPECT_EQ(*b, 2);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(store.computed(), 2);
  EXPECT_EQ(store.reused(), 1);
}

TEST(DerivedStore, ConcurrentRequestsComputeOnce) {
  DerivedStore store;
  std::atomic<int> calls{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([&] { EXPECT_EQ(*store.get<int>("k", [&] { return 7 + 0 * ++calls; }), 7); });
  for (auto& t : threads) t.join();
  EXPECT_EQ(calls.load(), 1);
  EXPECT_EQ(store.computed(), 1);
  EXPECT_EQ(store.reused(), 7);
}

TEST(DerivedStore, AComputationThatThrowsLeavesNoEntry) {
  DerivedStore store;
  EXPECT_THROW((void)store.get<int>("k", []() -> int { throw std::runtime_error("no"); }), std::runtime_error);
  EXPECT_EQ(*store.get<int>("k", [] { return 3; }), 3);
  EXPECT_EQ(store.computed(), 1);
}

TEST(DerivedStore, TheHookIsScopedToItsThread) {
  EXPECT_EQ(ff::current_derived_store(), nullptr);
  DerivedStore outer, inner;
  int calls = 0;
  {
    const ScopedDerivedStore a(&outer);
    EXPECT_EQ(ff::current_derived_store(), &outer);
    {
      const ScopedDerivedStore b(&inner);
      EXPECT_EQ(ff::current_derived_store(), &inner);
      std::thread([] { EXPECT_EQ(ff::current_derived_store(), nullptr); }).join();  // other threads: none
    }
    EXPECT_EQ(ff::current_derived_store(), &outer);
    (void)ff::shared_derived<int>("x", [&] { return ++calls; });
    (void)ff::shared_derived<int>("x", [&] { return ++calls; });
  }
  EXPECT_EQ(ff::current_derived_store(), nullptr);
  (void)ff::shared_derived<int>("x", [&] { return ++calls; });  // no store: computed again
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(outer.computed(), 1);
  EXPECT_EQ(outer.reused(), 1);
  EXPECT_EQ(inner.computed(), 0);
}

TEST(DerivedStore, KeysAreExact) {
  ff::KeyWriter a, b, c;
  a.add(0.1);
  b.add(0.1 + 1e-18);  // the same double (below half an ulp, 6.9e-18)
  c.add(std::nextafter(0.1, 1.0));
  EXPECT_EQ(a.text(), b.text());
  EXPECT_NE(a.text(), c.text());
  ff::KeyWriter s1, s2;
  s1.add(std::string("ab"));
  s1.add(std::string("c"));
  s2.add(std::string("a"));
  s2.add(std::string("bc"));
  EXPECT_NE(s1.text(), s2.text());  // lengths keep strings apart
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
