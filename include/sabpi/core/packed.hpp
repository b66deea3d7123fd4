// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// `Packed<T>`: how the library stores a value it keeps by the million (tree nodes, index
/// entries). Eigen's fixed-size vectorisable matrices are 16-byte aligned, which pads every
/// record holding one (a car's tree node was 128 bytes, 16 of them padding); their packed
/// form is the same matrix without the alignment requirement. Reading one back into an aligned
/// `T` is an implicit conversion; the values are identical.

#include <Eigen/Core>

namespace sabpi {

namespace detail {
template <class T>
struct packed_storage {
  using type = T;
};
template <class Scalar, int Rows, int Cols, int Options, int MaxRows, int MaxCols>
struct packed_storage<Eigen::Matrix<Scalar, Rows, Cols, Options, MaxRows, MaxCols>> {
  using type = Eigen::Matrix<Scalar, Rows, Cols, Options | Eigen::DontAlign, MaxRows, MaxCols>;
};
}  // namespace detail

/// `T` itself, or for a fixed-size Eigen matrix the same matrix with `Eigen::DontAlign`.
template <class T>
using Packed = typename detail::packed_storage<T>::type;

}  // namespace sabpi
