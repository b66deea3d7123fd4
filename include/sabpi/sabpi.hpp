#pragma once
/// \file
/// The umbrella header: `#include <sabpi/sabpi.hpp>` brings the whole library.
///
/// A hand-written list, one include per public header; internals under `sabpi/detail/` are
/// never listed. Every header listed here also compiles on its own (tests/quality).

#include <sabpi/concepts/concepts.hpp>
