#include "centric/task/selection.hpp"

#include <cstdio>

namespace centric {

bool Selection::worth_waiting() const {
  if (ok()) return false;
  for (const Rejection& r : rejected)
    if (r.busy) return true;
  return false;
}

std::string Selection::describe() const {
  std::string s;
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    const Candidate& c = ranked[i];
    char est[48];
    std::snprintf(est, sizeof est, " (est. %.2f s)", c.estimated_s);
    s += i == 0 ? "" : i == 1 ? "; also " : ", ";
    s += c.manipulator.name();
    s += " at ";
    s += c.site;
    s += est;
  }
  if (!rejected.empty()) {
    s += s.empty() ? "rejected: " : "; rejected: ";
    for (std::size_t i = 0; i < rejected.size(); ++i) {
      if (i > 0) s += "; ";
      s += rejected[i].manipulator;
      s += ": ";
      s += rejected[i].reason;
    }
  }
  if (s.empty()) s = "no manipulators in the service directory";
  return s;
}

std::string Team::describe() const {
  std::string s;
  for (std::size_t i = 0; i < members.size(); ++i) {
    if (i > 0) s += " and ";
    s += members[i].manipulator.name();
    s += " at ";
    s += members[i].site;
  }
  char est[48];
  std::snprintf(est, sizeof est, " (est. %.2f s)", estimated_s);
  return s + est;
}

std::string TeamSelection::describe() const {
  std::string s;
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    s += i == 0 ? "" : i == 1 ? "; also " : ", ";
    s += ranked[i].describe();
  }
  if (!rejected.empty()) {
    s += s.empty() ? "for half the load: " : "; for half the load: ";
    for (std::size_t i = 0; i < rejected.size(); ++i) {
      if (i > 0) s += "; ";
      s += rejected[i].manipulator + ": " + rejected[i].reason;
    }
  }
  if (s.empty()) s = "no two manipulators on different robots";
  return s;
}

}  // namespace centric
