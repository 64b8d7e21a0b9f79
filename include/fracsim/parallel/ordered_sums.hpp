#pragma once
// Sums over work items that come out the same to the last bit on any number of threads
// (docs/parallel.md, "Threads"): each work item sums its own part from zero, and the items' sums
// are added in item order. On one thread that is a Kokkos reduction, which adds them in that
// order as it goes; on more (or on a device) each item stores its sums and the host adds them
// in order afterwards, where a Kokkos reduction would add them in an order that depends on how
// the items were shared out.

#include "fracsim/parallel/kokkos_device.hpp"

#include <Kokkos_Core.hpp>

#include <array>

namespace fracsim {

/// Whether the kernels run on more than one thread (or on a device): then sums and rows are
/// put together in a second, ordered pass instead of as they go.
inline bool kernelsRunConcurrently() {
  // concurrency() is static in Kokkos 3.4 and a member in later Kokkos: called on an instance.
  // NOLINTNEXTLINE(readability-static-accessed-through-instance)
  const int threads = ExecutionSpace().concurrency();
  return threads > 1 || !Kokkos::SpaceAccessibility<ExecutionSpace, Kokkos::HostSpace>::accessible;
}

namespace detail {

/// The Kokkos reduction of orderedSums() on one thread: item i's sums added to the running ones.
template <int N, class Item> struct OrderedSumsReduction {
  using value_type = double[];
  using size_type = int;
  const unsigned value_count = N;
  Item item;

  KOKKOS_INLINE_FUNCTION void operator()(const int i, double sums[]) const {
    double part[N];
    item(i, part);
    for (int j = 0; j < N; ++j)
      sums[j] += part[j];
  }
  KOKKOS_INLINE_FUNCTION void init(double sums[]) const {
    for (int j = 0; j < N; ++j)
      sums[j] = 0.0;
  }
  KOKKOS_INLINE_FUNCTION void join(volatile double sums[], const volatile double more[]) const {
    for (int j = 0; j < N; ++j)
      sums[j] += more[j];
  }
};

} // namespace detail

/// The N sums over `items` work items of what `item(i, part)` sets in part[0..N) (every entry,
/// from zero), added in item order whatever the thread count.
template <int N, class Item>
std::array<double, N> orderedSums(const char* name, int items, const Item& item) {
  std::array<double, N> sums{};
  if (items <= 0)
    return sums;
  const Kokkos::RangePolicy<ExecutionSpace> policy(0, items);
  if (!kernelsRunConcurrently()) {
    Kokkos::parallel_reduce(name, policy, detail::OrderedSumsReduction<N, Item>{N, item},
                            sums.data());
    return sums;
  }
  const Kokkos::View<double* [N], DeviceType> parts(
      Kokkos::view_alloc(Kokkos::WithoutInitializing, "ordered sums"), items);
  Kokkos::parallel_for(
      name, policy, KOKKOS_LAMBDA(const int i) {
        double part[N];
        item(i, part);
        for (int j = 0; j < N; ++j)
          parts(i, j) = part[j];
      });
  const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), parts);
  for (int i = 0; i < items; ++i)
    for (int j = 0; j < N; ++j)
      sums[j] += host(i, j);
  return sums;
}

} // namespace fracsim
