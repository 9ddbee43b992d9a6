// The particle set: one vector per field, and the one list of fields that drives resize and reorder.
#pragma once

#include "solver/types.hpp"

#include <string_view>
#include <vector>

namespace sph {

// When a field's values must survive a reorder of the particles.
enum class FieldRole {
    State,     // the particle's state: always carried through a reorder
    StepStart, // copy of the state at the start of a step: carried through a reorder inside a step; while
               // in use (not empty: Verlet keeps only the positions, its history holds v and rho)
    Scratch,   // rates and derived terms, recomputed after every reorder
    History,   // the state of the step before (the Verlet integrator's): while in use (not empty), sized,
               // carried through every reorder and kept in a checkpoint like the state; empty otherwise
    Property,  // a property that only some cases give (the sliding walls' tangents): like History, empty
               // until a case sets it, then sized, carried and kept in a checkpoint like the state
};

// A sliding wall particle's unit tangent (either sense), in float: 8 bytes a particle, only where in use.
struct WallTangent {
    float x = 0.0f, y = 0.0f;
};

struct ParticleSet {
    // State.
    std::vector<Vec> r;             // position [m]
    std::vector<Vec> v;             // velocity [m/s]
    std::vector<Real> rho;          // density [kg/m^3]
    std::vector<Real> m;            // mass [kg]
    std::vector<ParticleType> type; // fluid, wall or moving body
    std::vector<std::int32_t> id;   // stable identity across reorders
    // Copies of the state at step start (predictor-corrector).
    std::vector<Vec> rStart;
    std::vector<Vec> vStart;
    std::vector<Real> rhoStart;
    // The state at the step before, for the Verlet integrator (empty when it is not in use).
    std::vector<Vec> vPrevious;
    std::vector<Real> rhoPrevious;
    // A property some cases give: for a wall or body particle that slides, its wall's tangent, along which
    // it exerts no force on fluid (solver/wall_slip.hpp); zero for fluid and walls that grip; empty when no
    // particle slides.
    std::vector<WallTangent> slip;
    // Derived from the equation of state after every update.
    std::vector<Real> p;         // pressure [Pa]
    std::vector<Real> c;         // sound speed [m/s]
    std::vector<Real> pOverRho2; // P / rho^2 [m^2/s^2 / (kg/m^3)]
    std::vector<Real> wall; // 1 for a wall or body particle, 0 for fluid: the type as the pair loop reads it
    std::vector<Real> bulk; // 1 for fluid away from its free surface (solver/tension_control.hpp), else 0
    // Rates.
    std::vector<Vec> dvdt;    // acceleration [m/s^2]
    std::vector<Vec> drdt;    // transport velocity (XSPH-corrected) [m/s]
    std::vector<Real> drhodt; // density rate [kg/m^3/s]
    std::vector<Real> muMax;  // max_b |h v_ab . r_ab / (r_ab^2 + eta^2)| [m/s], for the time step
    std::vector<Vec> gradC;   // concentration gradient sum_b V_b grad_a W_ab [1/m], for shifting
    std::vector<Real> divR;   // divergence of position -sum_b V_b r_ab . grad_a W_ab [-], for shifting

    // Calls f(name, role, vector) for every field: the single list that resize and reorder walk (a
    // History, StepStart or Property field only while it is in use: inUse).
    template <class Self, class F> static void forEachField(Self& s, F&& f) {
        f("position", FieldRole::State, s.r);
        f("velocity", FieldRole::State, s.v);
        f("density", FieldRole::State, s.rho);
        f("mass", FieldRole::State, s.m);
        f("type", FieldRole::State, s.type);
        f("id", FieldRole::State, s.id);
        f("position_start", FieldRole::StepStart, s.rStart);
        f("velocity_start", FieldRole::StepStart, s.vStart);
        f("density_start", FieldRole::StepStart, s.rhoStart);
        f("velocity_previous", FieldRole::History, s.vPrevious);
        f("density_previous", FieldRole::History, s.rhoPrevious);
        f("slip_tangent", FieldRole::Property, s.slip);
        f("pressure", FieldRole::Scratch, s.p);
        f("sound_speed", FieldRole::Scratch, s.c);
        f("p_over_rho2", FieldRole::Scratch, s.pOverRho2);
        f("wall", FieldRole::Scratch, s.wall);
        f("bulk", FieldRole::Scratch, s.bulk);
        f("acceleration", FieldRole::Scratch, s.dvdt);
        f("transport_velocity", FieldRole::Scratch, s.drdt);
        f("density_rate", FieldRole::Scratch, s.drhodt);
        f("mu_max", FieldRole::Scratch, s.muMax);
        f("concentration_gradient", FieldRole::Scratch, s.gradC);
        f("position_divergence", FieldRole::Scratch, s.divR);
    }

    int size() const { return static_cast<int>(r.size()); }
    // Whether a field of this role is kept: every field but a History, StepStart or Property field that is
    // empty.
    template <class Field> static bool inUse(FieldRole role, const Field& field) {
        return role == FieldRole::State || role == FieldRole::Scratch || !field.empty();
    }
    void resize(int n);
    // Appends one particle with the given state; the other fields are zero.
    void add(const Vec& position, const Vec& velocity, Real density, Real mass, ParticleType t);
    // Gathers the state, the history and (with carryStepStart) the step-start copies through perm (new
    // index k takes old perm[k]); the other fields are only resized. A perm shorter than the set drops the
    // particles it does not name.
    void reorder(const std::vector<int>& perm, bool carryStepStart);
    // Integrated by the fluid's equations.
    bool isFluid(int i) const { return type[i] == ParticleType::Fluid; }
    // Fluid to the pair sums of its neighbours: fluid or an open boundary's buffer.
    bool actsAsFluid(int i) const {
        return type[i] == ParticleType::Fluid || type[i] == ParticleType::Buffer;
    }
    // A wall or a (moving) body: what the wall terms and the wall pressure treat as boundary.
    bool isWallOrBody(int i) const { return type[i] == ParticleType::Wall || type[i] == ParticleType::Body; }
    // Whether some wall or body particle slides (a nonzero slip tangent).
    bool anyWallSlides() const;
};

} // namespace sph
