#pragma once
// std::sort as GCC's libstdc++ does it (introsort: median-of-three quicksort down to runs of
// 16, heapsort past a depth of 2 log2 n, then insertion sort), for the web build, whose C++
// library (libc++) sorts otherwise. std::sort is not stable: elements that compare equal end
// in an order that depends on the algorithm, and assimp's SpatialSort (Debian's libassimp,
// built with libstdc++) sums normals in that order. tests/web/obj_parity_test.cpp checks that
// gnuSort orders equal elements as libstdc++'s std::sort does.

#include <algorithm>
#include <cstddef>
#include <utility>

namespace illum::web {
namespace gnu_sort_detail {

template <class It, class Less>
void insertLinear(It last, Less less) {  // __unguarded_linear_insert
  auto value = std::move(*last);
  It next = last;
  --next;
  while (less(value, *next)) {
    *last = std::move(*next);
    last = next;
    --next;
  }
  *last = std::move(value);
}

template <class It, class Less>
void insertionSort(It first, It last, Less less) {  // __insertion_sort
  if (first == last) return;
  for (It i = first + 1; i != last; ++i) {
    if (less(*i, *first)) {
      auto value = std::move(*i);
      for (It j = i; j != first; --j) *j = std::move(*(j - 1));
      *first = std::move(value);
    } else {
      insertLinear(i, less);
    }
  }
}

template <class It, class T, class Less>
void pushHeap(It first, std::ptrdiff_t hole, std::ptrdiff_t top, T value, Less less) {
  std::ptrdiff_t parent = (hole - 1) / 2;
  while (hole > top && less(*(first + parent), value)) {
    *(first + hole) = std::move(*(first + parent));
    hole = parent;
    parent = (hole - 1) / 2;
  }
  *(first + hole) = std::move(value);
}

template <class It, class T, class Less>
void adjustHeap(It first, std::ptrdiff_t hole, std::ptrdiff_t len, T value, Less less) {
  const std::ptrdiff_t top = hole;
  std::ptrdiff_t child = hole;
  while (child < (len - 1) / 2) {
    child = 2 * (child + 1);
    if (less(*(first + child), *(first + (child - 1)))) --child;
    *(first + hole) = std::move(*(first + child));
    hole = child;
  }
  if ((len & 1) == 0 && child == (len - 2) / 2) {
    child = 2 * (child + 1);
    *(first + hole) = std::move(*(first + (child - 1)));
    hole = child - 1;
  }
  pushHeap(first, hole, top, std::move(value), less);
}

template <class It, class Less>
void heapSort(It first, It last, Less less) {  // __partial_sort(first, last, last)
  const std::ptrdiff_t len = last - first;
  if (len >= 2) {
    for (std::ptrdiff_t parent = (len - 2) / 2;; --parent) {
      auto value = std::move(*(first + parent));
      adjustHeap(first, parent, len, std::move(value), less);
      if (parent == 0) break;
    }
  }
  while (last - first > 1) {
    --last;
    auto value = std::move(*last);
    *last = std::move(*first);
    adjustHeap(first, std::ptrdiff_t(0), last - first, std::move(value), less);
  }
}

template <class It, class Less>
void medianToFirst(It result, It a, It b, It c, Less less) {
  if (less(*a, *b)) {
    if (less(*b, *c))
      std::iter_swap(result, b);
    else if (less(*a, *c))
      std::iter_swap(result, c);
    else
      std::iter_swap(result, a);
  } else if (less(*a, *c)) {
    std::iter_swap(result, a);
  } else if (less(*b, *c)) {
    std::iter_swap(result, c);
  } else {
    std::iter_swap(result, b);
  }
}

template <class It, class Less>
It partition(It first, It last, It pivot, Less less) {  // __unguarded_partition
  for (;;) {
    while (less(*first, *pivot)) ++first;
    --last;
    while (less(*pivot, *last)) --last;
    if (!(first < last)) return first;
    std::iter_swap(first, last);
    ++first;
  }
}

template <class It, class Less>
void introsortLoop(It first, It last, int depth, Less less) {
  while (last - first > 16) {
    if (depth == 0) {
      heapSort(first, last, less);
      return;
    }
    --depth;
    const It mid = first + (last - first) / 2;
    medianToFirst(first, first + 1, mid, last - 1, less);
    const It cut = partition(first + 1, last, first, less);
    introsortLoop(cut, last, depth, less);
    last = cut;
  }
}

}  // namespace gnu_sort_detail

/// Sorts [first, last) by `less` exactly as libstdc++'s std::sort orders it.
template <class It, class Less>
void gnuSort(It first, It last, Less less) {
  using namespace gnu_sort_detail;
  if (first == last) return;
  int lg = 0;
  for (std::ptrdiff_t n = last - first; n > 1; n >>= 1) ++lg;
  introsortLoop(first, last, 2 * lg, less);
  if (last - first > 16) {
    insertionSort(first, first + 16, less);
    for (It i = first + 16; i != last; ++i) insertLinear(i, less);
  } else {
    insertionSort(first, last, less);
  }
}

}  // namespace illum::web
