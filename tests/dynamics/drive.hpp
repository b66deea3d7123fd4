// SPDX-License-Identifier: MIT
#pragma once
// What the dynamics tests share.

namespace sabpi::test {

/// Steps n times from x under the constant control u.
template <class D>
typename D::State drive(const D& d, typename D::State x, const typename D::Control& u, double dt,
                        int n) {
  for (int i = 0; i < n; ++i) x = d.step(x, u, dt);
  return x;
}

}  // namespace sabpi::test
