#pragma once
// numpy helpers shared by the control and kinematics bindings: 1-D float64 inputs and freshly
// allocated 1-D outputs owned by a capsule.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <cstddef>
#include <string>
#include <utility>

#include "tread/error.hpp"

namespace tread::bindings {

/** A read-only 1-D float64 array (other dtypes are converted by nanobind). */
using InArray = nanobind::ndarray<const double, nanobind::ndim<1>, nanobind::c_contig,
                                  nanobind::device::cpu>;
/** A 1-D numpy array returned to Python. */
template <class T>
using OutArray = nanobind::ndarray<nanobind::numpy, T, nanobind::ndim<1>>;

/** A new numpy array of n elements and a pointer to fill it through. */
template <class T = double>
std::pair<OutArray<T>, T*> new_array(std::size_t n) {
  T* data = new T[n == 0 ? 1 : n]();
  nanobind::capsule owner(data, [](void* p) noexcept { delete[] static_cast<T*>(p); });
  return {OutArray<T>(data, {n}, owner), data};
}

/** Throws ValueError unless the arrays have the same length. */
inline void require_same_length(const char* a_name, const InArray& a, const char* b_name,
                                const InArray& b) {
  if (a.shape(0) != b.shape(0)) {
    throw_invalid_message(std::string(a_name) + " and " + b_name +
                          " must have the same length, got " + std::to_string(a.shape(0)) +
                          " and " + std::to_string(b.shape(0)));
  }
}

}  // namespace tread::bindings
