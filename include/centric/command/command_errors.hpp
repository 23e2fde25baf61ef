// Errors of the command layer. Each message names the command, the objects and the values.
#pragma once

#include "centric/error.hpp"

#include <exception>
#include <string>

namespace centric {

/// A command used against its lifecycle (executed twice, undo of a command that cannot be undone).
class CommandStateError : public InvalidState {
 public:
  using InvalidState::InvalidState;
};

/// No object along the chain of responsibility could handle a command; the message lists each
/// object tried and why it refused ("box1: resting, no manipulator holds it").
class NoHandlerError : public Error {
 public:
  using Error::Error;
};

/// A command that was cancelled (by cancel(), or because a sibling in a macro failed).
class CommandCancelled : public Error {
 public:
  using Error::Error;
};

/// The robot control ended a motion, a gripper action or a wait other than successfully
/// (fault, stop); the message carries the control's reason.
class ExecutionFailed : public Error {
 public:
  using Error::Error;
};

/// A macro command whose child failed; cause() is the child's own error (NoHandlerError,
/// MotionError, ...).
class CommandFailed : public Error {
 public:
  CommandFailed(const std::string& message, std::exception_ptr cause) : Error(message), cause_(std::move(cause)) {}
  std::exception_ptr cause() const { return cause_; }

 private:
  std::exception_ptr cause_;
};

}  // namespace centric
