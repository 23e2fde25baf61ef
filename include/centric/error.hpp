// centric's exception hierarchy: every error a user can cause (bad input, unknown names,
// impossible requests) is a centric::Error whose message names the offending thing and value.
// The families, and which class says what, are in ARCHITECTURE.md ("Errors"). Hot loops do not
// throw; they return status values (see e.g. FrameGraph::try_lookup).
#pragma once

#include <stdexcept>
#include <string>

namespace centric {

/// Base of all centric errors.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An argument outside its documented domain (a non-unit quaternion, a negative mass, ...).
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

/// A valid request that the current state does not allow (a gripper that already holds, an
/// object something still hangs from, a command executed twice): retry after the state changed.
class InvalidState : public Error {
 public:
  using Error::Error;
};

/// A broken invariant of centric itself, not anything a caller did: a defect to report, with
/// the values that broke it.
class InternalError : public Error {
 public:
  using Error::Error;
};

}  // namespace centric
