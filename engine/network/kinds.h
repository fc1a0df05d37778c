// Factories of the built-in oscillator kinds (one file each); see engine/network/block.h.
#pragma once

#include "engine/network/block.h"

namespace sp::network {

/// Eq. 6: dphi/dt = omega + sum_i K_i sin(phi_i - phi - psi_i).
std::unique_ptr<Block> make_phase_block(const spec::Oscillator&, engine::BuildContext&);
/// Hopf normal form in polar coordinates: dr/dt = gamma (mu - r^2) r, dphi/dt = omega + coupling.
std::unique_ptr<Block> make_hopf_block(const spec::Oscillator&, engine::BuildContext&);
/// Adaptive-frequency oscillator pool (Righetti et al. 2006, Ronsse et al. 2011).
std::unique_ptr<Block> make_afo_block(const spec::Oscillator&, engine::BuildContext&);
/// Matsuoka's two-neuron oscillator (Matsuoka 1985).
std::unique_ptr<Block> make_matsuoka_block(const spec::Oscillator&, engine::BuildContext&);
/// A Kuramoto network given by a gain matrix: dphi_i/dt = omega_i + sum_j K_ij sin(phi_j - phi_i).
std::unique_ptr<Block> make_kuramoto_block(const spec::Oscillator&, engine::BuildContext&);

/// Declares "name.output"; returns the slot (invalid when the context refused it).
engine::SignalSlot declare(Linker& link, const Block& b, const std::string& output, int size, bool phase);
/// Writes v into the slot if it is valid.
inline void put(double* signals, const engine::SignalSlot& s, double v) {
  if (s.valid()) signals[s.offset] = v;
}

}  // namespace sp::network
