// Building and evaluating engines allocates nothing: every heap entry point is replaced by a
// counting one, and the count must stay at zero while the library works.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdlib>
#include <new>

#include "paper_shaped.hpp"
#include "tsk.hpp"

// GCC cannot see that the replaced new and delete below are a matching pair.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
bool g_counting = false;
std::size_t g_allocations = 0;
void note() {
  if (g_counting) ++g_allocations;
}
}  // namespace

// The C allocator too (glibc lets a program interpose it); sanitizers own it in their builds
// (gcc defines __SANITIZE_ADDRESS__, clang 14 answers __has_feature).
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TSK_ADDRESS_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(TSK_ADDRESS_SANITIZER)
#define TSK_COUNTS_MALLOC 0
static void* raw_malloc(std::size_t n) { return std::malloc(n); }
#else
#define TSK_COUNTS_MALLOC 1
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  note();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
}
static void* raw_malloc(std::size_t n) { return __libc_malloc(n); }
#endif

// operator new/delete, all forms that allocate; each call counts once.
void* operator new(std::size_t n) {
  note();
  if (void* p = raw_malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  note();
  return raw_malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

template <typename F>
std::size_t allocations_during(F&& f) {
  g_allocations = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations;
}

TEST(NoAlloc, CounterSeesAllocations) {
  // Proves the test can fail: a real allocation is counted.
  const std::size_t n = allocations_during([] {
    int* volatile p = new int(3);
    delete p;
  });
  EXPECT_EQ(n, 1u);
#if TSK_COUNTS_MALLOC
  const std::size_t m = allocations_during([] {
    void* volatile p = std::malloc(16);
    std::free(p);
  });
  EXPECT_EQ(m, 1u);
#endif
}

template <typename T>
void build_and_run() {
  paper_shaped::Fast<T> fast;
  paper_shaped::General<T> general;
  ASSERT_EQ(paper_shaped::build(fast), tsk::Status::Ok);
  ASSERT_EQ(paper_shaped::build(general), tsk::Status::Ok);
  T sink = 0;
  for (int k = -4000; k <= 4000; ++k) {
    const T x = static_cast<T>(k) / T(100);
    T y[2] = {};
    fast.evaluate(x, y);
    sink += y[0];
    general.evaluate(&x, y);
    sink += y[1];
  }
  T bad = std::numeric_limits<T>::quiet_NaN(), y[2] = {};
  EXPECT_EQ(fast.evaluate(bad, y), tsk::Status::NonFiniteInput);
  EXPECT_EQ(general.evaluate(&bad, y), tsk::Status::NonFiniteInput);
  EXPECT_NE(sink, T(0));
}

TEST(NoAlloc, BuildingAndEvaluatingDouble) {
  EXPECT_EQ(allocations_during(build_and_run<double>), 0u);
}

TEST(NoAlloc, BuildingAndEvaluatingFloat) {
  EXPECT_EQ(allocations_during(build_and_run<float>), 0u);
}

TEST(NoAlloc, GeneralEngineWithEveryShape) {
  const std::size_t n = allocations_during([] {
    tsk::Engine<double, 2, 2, 10, 10> e;
    const tsk::Index a = e.add_input();
    const tsk::Index b = e.add_input({-1.0, 1.0, true});
    e.add_output();
    e.add_output({tsk::Defuzzifier::WeightedSum});
    const tsk::Term<double> terms[] = {tsk::triangle(-1.0, 0.0, 1.0),
                                       tsk::trapezoid(-2.0, -1.0, 1.0, 2.0),
                                       tsk::rectangle(-1.0, 1.0),
                                       tsk::gaussian(0.0, 1.0),
                                       tsk::bell(0.0, 1.0, 2.0),
                                       tsk::sigmoid(0.0, 3.0),
                                       tsk::s_shape(-1.0, 1.0),
                                       tsk::z_shape(-1.0, 1.0),
                                       tsk::pi_shape(-2.0, -1.0, 1.0, 2.0),
                                       tsk::ramp(-1.0, 1.0)};
    e.set_conjunction(tsk::Conjunction::Product);
    for (tsk::Index i = 0; i < 10; ++i) {
      const tsk::Index t = e.add_term(i % 2 ? a : b, terms[i]);
      const tsk::Index r = e.add_rule(0.9);
      e.add_condition(r, t, i % 3 == 0);
      e.set_linear(r, 0, {1.0, -1.0}, 0.5);
      e.set_constant(r, 1, static_cast<double>(i));
    }
    ASSERT_EQ(e.validate(), tsk::Status::Ok);
    double x[2] = {0.3, -0.2}, y[2] = {};
    for (int k = 0; k < 1000; ++k) {
      x[0] = -2.0 + k * 0.004;
      e.evaluate(x, y);
    }
  });
  EXPECT_EQ(n, 0u);
}

TEST(NoAlloc, MamdaniEngineNineByNine) {
  const std::size_t n = allocations_during([] {
    tsk::MamdaniEngine<double, 2, 1, 18, 9, 81> e;
    const tsk::Index x0 = e.add_input();
    const tsk::Index x1 = e.add_input();
    const tsk::Index y = e.add_output({-9.0, 9.0, 0.0, tsk::Aggregation::ProbabilisticSum});
    tsk::Index in[18], out[9];
    for (int k = 0; k < 9; ++k) {
      const double c = k - 4.0;
      in[k] = e.add_input_term(x0, tsk::triangle(c - 1.0, c, c + 1.0));
      in[9 + k] = e.add_input_term(x1, tsk::gaussian(c, 0.7));
      out[k] = e.add_output_term(y, tsk::triangle(2.0 * c - 2.0, 2.0 * c, 2.0 * c + 2.0));
    }
    for (int i = 0; i < 9; ++i) {
      for (int j = 0; j < 9; ++j) {
        const tsk::Index r = e.add_rule();
        e.add_condition(r, in[i]);
        e.add_condition(r, in[9 + j], j == 8);
        e.add_conclusion(r, out[(i + j) / 2]);
      }
    }
    e.set_implication(tsk::Implication::Product);
    ASSERT_EQ(e.validate(), tsk::Status::Ok);
    double x[2] = {0.0, 0.3}, u = 0.0, sink = 0.0;
    for (int k = 0; k < 500; ++k) {
      x[0] = -5.0 + k * 0.02;
      e.evaluate(x, &u);
      sink += u;
    }
    EXPECT_NE(sink, 0.0);
  });
  EXPECT_EQ(n, 0u);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
