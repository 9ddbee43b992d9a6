// An open channel in the frame of a body at rest: the water flows in -x, enters through an inflow buffer
// at the upstream end, leaves through an outflow buffer behind a damping zone at the downstream end, and
// the bottom runs with it as a belt.
//
//   outflow buffer | damping zone |        fluid (the body in it)        | inflow buffer
//   [outflowX - W, outflowX]  [outflowX, dampingEnd]            ...       [inflowX, inflowX + W]
//
// - The inflow buffer holds the undisturbed water: particles on the dx lattice at the still level, with
//   hydrostatic density (fixed) and the stream's velocity. One that crosses inflowX becomes fluid, and a
//   copy of it W further upstream takes its place, so the buffer stays a whole lattice and fixes the
//   level and speed of the water that enters.
// - A fluid particle that crosses outflowX joins the outflow buffer: its density is frozen and it moves
//   at the outflow's velocity until it leaves the buffer at outflowX - W, where it is dropped. The buffer
//   gives the fluid beside it a full kernel support. Over the damping zone the fluid's velocity is relaxed
//   toward the outflow's, so that the wake's waves are absorbed before they reach the buffer.
// - The outflow lets long waves out: its velocity is the stream's plus sqrt(g / d) eta along the stream,
//   eta the water's mean level over the damping zone (Sommerfeld's condition for a long wave leaving,
//   u' = c eta / d with c = sqrt(g d)); a fixed outflow velocity would send them back up the channel. In
//   a steady state eta = 0: the outflow carries the inflow's volume.
// - With an inflow zone (inflowZone > 0) the inflow lets long waves out upstream as well: its velocity is
//   the stream's less sqrt(g / d) eta_in along it, eta_in the level over the zone just downstream of
//   inflowX (the same condition for a long wave running upstream). A fixed inflow velocity holds in the
//   water that a body's drag pushes ahead of it, as the towed tank's far wall does (cases/transom/
//   README.md); the buffer's own particles stay at the still level.
// - The bottom's particles (type Body, moved at the stream's velocity) are a belt: one that passes
//   beltStart moves forward by beltLength.
// - The frame is the body's: while the stream speeds up, the fluid feels the frame's force d stream / dt.
// - With a stream hold (solver/stream_hold.hpp) the stream's speed is the prescribed one plus a correction
//   that the hold moves at a rate measured at each step's start, so that the water passes the body at the
//   hold's speed; the correction is the channel's one state besides the particles (a checkpoint stores
//   it: streamCorrection, resumeStream).
// Particles are dropped and added in index order at the start of a step, so a run is the same at any
// thread count, and a checkpoint (which stores the particles) resumes it exactly.
#pragma once

#include "solver/boundary_motion.hpp"
#include "solver/particles.hpp"
#include "solver/stream_hold.hpp"

#include <vector>

namespace sph {

struct OpenChannel {
    PrescribedMotion stream; // prescribed velocity of the undisturbed water in this frame [m/s]
    Real inflowX = 0.0;      // upstream end of the fluid [m]
    Real outflowX = 0.0;     // downstream end of the fluid [m]
    Real bufferWidth = 0.0;  // W, a whole number of dx, at least the kernel's support [m]
    Real dampingEnd = 0.0;   // the damping zone's upstream end (> outflowX) [m]
    Real dampingRate = 0.0;  // relaxation rate at outflowX, falling as distance^2 to 0 at dampingEnd [1/s]
    Real beltStart = 0.0;    // a bottom particle downstream of this ... [m]
    Real beltLength = 0.0;   // ... moves this far upstream (a whole number of dx) [m]
    Real depth = 0.0;        // the undisturbed water's depth d [m]
    Real gravity = 9.81;     // g [m/s^2]
    Real dx = 0.0;           // the particles' spacing: a fluid particle stands for dx^2 of water [m]
    Real inflowZone = 0.0;   // length of the zone [inflowX - it, inflowX] whose level the inflow answers;
                             // 0: the inflow's velocity is the stream's [m]
    StreamHold hold;         // the speed the water passes the body at; speed 0: none

    // The undisturbed water's velocity at t, in this frame, and the belt's: the prescribed stream plus
    // the hold's correction along it [m/s].
    Vec streamVelocity(Real t) const;
    // The frame's force per unit mass at time t: d streamVelocity / dt [m/s^2].
    Vec frameForce(Real t) const;
    // Measures the outflow and inflow levels; inflow buffer particles that crossed inflowX become fluid (and
    // their copies W upstream, buffer); fluid that crossed outflowX becomes outflow buffer at the outflow's
    // velocity; buffer particles past outflowX - W are dropped; belt particles past beltStart move forward.
    void exchange(ParticleSet& ps, Real t);
    // The same, but the particles to drop are left in the set: when there are any, it returns true and
    // `keep` lists the others (ascending indices, the added copies last) for the caller to gather, as the
    // grid's rebuild does (Simulation::step), instead of a gather of every field here and another there.
    bool exchange(ParticleSet& ps, Real t, std::vector<int>& keep);
    // Sets the inflow buffer's velocity to inflowVelocity(t), the outflow buffer's to outflowVelocity(t),
    // the belt's to streamVelocity(t).
    void applyBoundaryVelocity(ParticleSet& ps, Real t) const;
    // Moves the hold's correction on to the step's end t (after exchange at its start).
    void finishStep(Real t);
    // Relaxes the fluid's velocity toward outflowVelocity(t) over the damping zone for a step of dt.
    void damp(ParticleSet& ps, Real t, Real dt) const;
    // The water's mean level over the damping zone above the undisturbed one [m]: the fluid particles'
    // area (dx^2 each) weighted by sin^2 across the zone, so that a particle's crossing changes it smoothly.
    Real outflowLevel(const ParticleSet& ps) const;
    // The same over the inflow zone [inflowX - inflowZone, inflowX]; 0 without a zone.
    Real inflowLevel(const ParticleSet& ps) const;
    // The stream's velocity at t plus sqrt(g / d) times the latest exchange's outflow level, along it.
    Vec outflowVelocity(Real t) const;
    // The stream's velocity at t less sqrt(g / d) times the latest exchange's inflow level, along it.
    Vec inflowVelocity(Real t) const;
    // The hold's correction of the stream's speed along it at the last step's end [m/s].
    Real streamCorrection() const { return correction_; }
    // Takes a checkpoint's correction back at its time t.
    void resumeStream(Real correction, Real t);

  private:
    // The stream's direction once the hold acts, along which it corrects the speed and measures the water.
    Vec holdDirection() const;

    Real outflowLevel_ = 0.0; // measured at the start of each step, by exchange()
    Real inflowLevel_ = 0.0;  // the same
    Real correction_ = 0.0;   // the hold's correction at correctionTime_ [m/s]
    Real correctionTime_ = 0.0;
    Real correctionRate_ = 0.0; // d correction / dt over the step, measured by exchange() [m/s^2]
};

} // namespace sph
