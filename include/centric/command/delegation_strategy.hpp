// DelegationStrategy: the object cannot execute a command itself, so it hands it to its parent
// (Chain of Responsibility): it finds the parent — for a frame the object owning it, for an
// object the object owning the frame it hangs from — takes the Transformation of that edge
// (GeometricTransformation unless the cell was given another), rewrites the command, and
// executes the rewritten command, which the parent's own strategy processes. The original
// command follows the rewritten one (status, progress, cancel) and both share one trace.
//
// A frame whose relation to its object is not rigid (a robot's link frames) is handed to the
// owner unchanged: the owner's strategy knows how its own frames move.
#pragma once

#include "centric/command/processing_strategy.hpp"

namespace centric {

class DelegationStrategy final : public ProcessingStrategy {
 public:
  std::string name() const override { return "Delegation"; }
  bool takes_early_motions() const override { return true; }
  std::string accepts() const override { return "any command its parent accepts"; }
  void process(const CommandableObject& object, Command& command) override;
};

}  // namespace centric
