// Issue 16: the physics inner loop allocates nothing once it runs. This binary replaces the C
// allocator (malloc, calloc, realloc, and the aligned forms; operator new and ODE's dAlloc both end
// there) with counting wrappers around glibc's own, so a test can count every heap allocation a
// stretch of code makes on its thread, C++ or C, bcisim's or a library's.
//
// Measured: 0 allocations per 1 ms communication step of the geared ODE Jaco (CVODE motors,
// dWorldStep) and of a lone DcMotor, in motion, once warmed up.
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "models/arm/geared_ode_arm.hpp"
#include "models/plant/dc_motor.hpp"

namespace {
thread_local bool counting = false;
thread_local std::int64_t allocations = 0;
void note() {
  if (counting) ++allocations;
}
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t n);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t n);
void* __libc_memalign(std::size_t alignment, std::size_t n);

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
void* memalign(std::size_t alignment, std::size_t n) {
  note();
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  note();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  note();
  *out = __libc_memalign(alignment, n);
  return *out != nullptr ? 0 : 12 /* ENOMEM */;
}
}

namespace bcisim {
namespace {

double seconds_at(std::int64_t k) { return static_cast<double>(k * 1'000'000) * 1e-9; }

// Allocations made on this thread while f runs.
template <class F>
std::int64_t allocations_in(F&& f) {
  allocations = 0;
  counting = true;
  f();
  counting = false;
  return allocations;
}

TEST(Allocation, TheCounterSeesCxxAndCAllocations) {
  const std::int64_t n = allocations_in([] {
    auto* p = new std::array<double, 64>{};
    void* q = std::malloc(100);
    delete p;
    std::free(q);
  });
  EXPECT_EQ(n, 2);
}

TEST(Allocation, AGearedOdeArmStepAllocatesNothing) {
  auto created = arm::GearedOdeArm::create({});
  ASSERT_TRUE(created) << created.error;
  arm::GearedOdeArm& a = **created.value;
  a.set_braked(0, true);   // the loop's case: one joint free, the rest welded
  a.set_braked(2, true);
  const std::array<double, 3> volts{0.0, 2.0, 0.0};
  std::int64_t k = 1;
  for (; k <= 100; ++k) ASSERT_TRUE(a.advance_to(seconds_at(k), volts));   // warm-up: relock, first steps
  const std::int64_t n = allocations_in([&] {
    for (std::int64_t end = k + 1000; k < end; ++k) (void)a.advance_to(seconds_at(k), volts);
  });
  ASSERT_FALSE(a.failed()) << a.failure_reason();
  std::printf("geared ODE arm: %lld allocations in 1000 steps\n", static_cast<long long>(n));
  EXPECT_EQ(n, 0);
}

TEST(Allocation, AllThreeJointsFreeAllocateNothingEither) {
  auto created = arm::GearedOdeArm::create({});
  ASSERT_TRUE(created) << created.error;
  arm::GearedOdeArm& a = **created.value;
  const std::array<double, 3> volts{1.0, 2.0, -1.0};
  std::int64_t k = 1;
  for (; k <= 100; ++k) ASSERT_TRUE(a.advance_to(seconds_at(k), volts));
  const std::int64_t n = allocations_in([&] {
    for (std::int64_t end = k + 1000; k < end; ++k) (void)a.advance_to(seconds_at(k), volts);
  });
  ASSERT_FALSE(a.failed()) << a.failure_reason();
  EXPECT_EQ(n, 0);
}

TEST(Allocation, ADcMotorStepAllocatesNothing) {
  plant::DcMotor motor;
  const plant::VoltageProfile eq11{4.0, 0.5, 0.0};
  std::int64_t k = 1;
  for (; k <= 10; ++k) ASSERT_TRUE(motor.advance_to(seconds_at(k), 0.0, 0.01, eq11).ok);
  const std::int64_t n = allocations_in([&] {
    for (std::int64_t end = k + 1000; k < end; ++k) (void)motor.advance_to_ramped(seconds_at(k), 0.0, 0.01, eq11);
  });
  EXPECT_EQ(n, 0);
}

}  // namespace
}  // namespace bcisim
