// The signal table: every value that flows between stages of the run loop (sensors,
// estimators, the oscillator network, controllers, actuators) is a named slot in one flat
// vector of doubles that lives in the run state. Names are "entity.signal" (a scalar or a
// vector); "entity.signal[i]" selects one element.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dsl/spec/common.h"

namespace sp::engine {

struct SignalSlot {
  int offset = -1;
  int size = 0;
  bool phase = false;   ///< phase-valued: kept unwrapped, wrapped to [0, 2 pi) for output
  bool valid() const { return offset >= 0; }
};

class SignalTable {
 public:
  /// Adds a signal; returns an invalid slot if the name is taken.
  SignalSlot add(const std::string& name, int size, bool phase = false, spec::Span span = {});
  /// Finds "name" or "name[i]" (the latter a size-1 view of one element).
  std::optional<SignalSlot> find(const std::string& name) const;
  /// Names in the order they were added, with their slots.
  const std::vector<std::pair<std::string, SignalSlot>>& entries() const { return entries_; }
  int total_size() const { return total_; }
  /// Closest existing name, for "did you mean" notes; empty if none is close.
  std::string closest(const std::string& name) const;
  /// Every signal name, in the order added.
  std::vector<std::string> names() const;

 private:
  std::vector<std::pair<std::string, SignalSlot>> entries_;
  std::vector<spec::Span> spans_;
  int total_ = 0;
};

}  // namespace sp::engine
