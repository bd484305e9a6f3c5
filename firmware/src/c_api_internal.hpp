// c_api_internal.hpp — what the C API's translation units share (c_api.cpp: the standard set;
// c_api_passive.cpp: the passive-magnetic set): the scalar-to-C-type map, the storage slots and the
// conversions. Not installed; not part of the API.
#pragma once

#include <cstdint>

#include "attsim/attsim.h"
#include "attsim/sim/simulator.hpp"

namespace attsim::c_api {


using attsim::Status;

constexpr std::uint32_t kMagic = 0x41545453u;  // "ATTS"

template <typename T> struct Slot {
  std::uint32_t magic;
  attsim::Simulator<T> sim;
};

constexpr std::uint32_t kPassiveMagic = 0x41545450u;  // "ATTP"

template <typename T> using PassiveSim = attsim::Simulator<T, attsim::PassiveMagneticModels<T, ATTSIM_ROD_CAPACITY>>;
template <typename T> struct PassiveSlot {
  std::uint32_t magic;
  PassiveSim<T> sim;
};

template <typename T> struct Api;  // maps a scalar to its C types
template <> struct Api<float> {
  using Params = attsim_params_f;
  using Storage = attsim_sim_f;
  using Torques = attsim_torques_f;
  using PassiveParams = attsim_passive_params_f;
  using PassiveStorage = attsim_passive_sim_f;
  using PassiveTorques = attsim_passive_torques_f;
  using Rod = attsim_rod_f;
};
template <> struct Api<double> {
  using Params = attsim_params_d;
  using Storage = attsim_sim_d;
  using Torques = attsim_torques_d;
  using PassiveParams = attsim_passive_params_d;
  using PassiveStorage = attsim_passive_sim_d;
  using PassiveTorques = attsim_passive_torques_d;
  using Rod = attsim_rod_d;
};

static_assert(sizeof(Slot<float>) <= sizeof(attsim_sim_f), "attsim_sim_f storage too small");
static_assert(sizeof(Slot<double>) <= sizeof(attsim_sim_d), "attsim_sim_d storage too small");
static_assert(alignof(Slot<float>) <= alignof(attsim_sim_f), "attsim_sim_f storage under-aligned");
static_assert(alignof(Slot<double>) <= alignof(attsim_sim_d), "attsim_sim_d storage under-aligned");
static_assert(sizeof(PassiveSlot<float>) <= sizeof(attsim_passive_sim_f), "attsim_passive_sim_f storage too small");
static_assert(sizeof(PassiveSlot<double>) <= sizeof(attsim_passive_sim_d), "attsim_passive_sim_d storage too small");
static_assert(alignof(PassiveSlot<float>) <= alignof(attsim_passive_sim_f), "attsim_passive_sim_f under-aligned");
static_assert(alignof(PassiveSlot<double>) <= alignof(attsim_passive_sim_d), "attsim_passive_sim_d under-aligned");

inline attsim_status to_c(Status s) { return static_cast<attsim_status>(s); }

template <typename T> Slot<T>* slot(typename Api<T>::Storage* s) { return reinterpret_cast<Slot<T>*>(&s->opaque); }
template <typename T> const Slot<T>* slot(const typename Api<T>::Storage* s) {
  return reinterpret_cast<const Slot<T>*>(&s->opaque);
}


template <typename T> void copy3(const attsim::Vec3<T>& v, T out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = v(i);
}
template <typename T> attsim::Vec3<T> vec3(const T in[3]) { return attsim::Vec3<T>(in[0], in[1], in[2]); }

template <typename T> attsim_status params_default(typename Api<T>::Params* p) {
  if (p == nullptr) return ATTSIM_NULL_ARGUMENT;
  const attsim::SimulatorParams<T> d;
  for (int i = 0; i < 3; ++i) {
    p->inertia[i] = d.inertia(i);
    p->magnet_dipole[i] = T(0);
    p->shell_axis[i] = i == 2 ? T(1) : T(0);
    p->center_of_pressure[i] = T(0);
    p->omega_BN_B[i] = d.omega_BN_B(i);
  }
  p->orbit_radius = d.orbit.radius;
  p->inclination = d.orbit.inclination;
  p->arg_latitude0 = d.orbit.arg_latitude0;
  p->mu = d.orbit.mu;
  p->field_equatorial = d.field.equatorial;
  p->field_reference_radius = d.field.reference_radius;
  p->gravity_gradient_enabled = 1;
  p->magnet_enabled = 0;
  p->shell_enabled = 0;
  p->shell_k = T(0);
  p->aero_enabled = 0;
  p->drag_force = T(0);
  for (int i = 0; i < 4; ++i) p->q_OB[i] = d.q_OB(i);
  p->dt = d.dt;
  p->t0 = d.t0;
  return ATTSIM_OK;
}

template <typename T>
Status to_params(const typename Api<T>::Params& c, attsim::SimulatorParams<T>& p) {
  p.inertia = vec3<T>(c.inertia);
  p.orbit.radius = c.orbit_radius;
  p.orbit.inclination = c.inclination;
  p.orbit.arg_latitude0 = c.arg_latitude0;
  p.orbit.mu = c.mu;
  p.field.equatorial = c.field_equatorial;
  p.field.reference_radius = c.field_reference_radius;
  p.gravity_gradient.enabled = c.gravity_gradient_enabled != 0;
  p.magnet.enabled = c.magnet_enabled != 0;
  p.magnet.m_B = vec3<T>(c.magnet_dipole);
  if (c.shell_enabled != 0) {
    const Status s = attsim::make_shell<T>(c.shell_k, vec3<T>(c.shell_axis), p.shell);
    if (s != Status::ok) return s;
  }
  p.aero.enabled = c.aero_enabled != 0;
  p.aero.force = c.drag_force;
  p.aero.r_cp_B = vec3<T>(c.center_of_pressure);
  p.q_OB = attsim::Vec4<T>(c.q_OB[0], c.q_OB[1], c.q_OB[2], c.q_OB[3]);
  p.omega_BN_B = vec3<T>(c.omega_BN_B);
  p.dt = c.dt;
  p.t0 = c.t0;
  return Status::ok;
}

template <typename T> attsim_status init(typename Api<T>::Storage* storage, const typename Api<T>::Params* c) {
  if (storage == nullptr || c == nullptr) return ATTSIM_NULL_ARGUMENT;
  attsim::SimulatorParams<T> p;
  Status s = to_params<T>(*c, p);
  if (s != Status::ok) return to_c(s);
  s = attsim::validate(p);  // validated before the storage is touched, so a rejected init keeps it
  if (s != Status::ok) return to_c(s);
  Slot<T>* out = new (&storage->opaque) Slot<T>{};
  out->sim.init(p);  // cannot fail: p is valid
  out->magic = kMagic;
  return ATTSIM_OK;
}

// The initialised simulator in storage, or null with `status` set.
template <typename Storage, typename SlotT> SlotT* ready(Storage* storage, attsim_status& status) {
  if (storage == nullptr) {
    status = ATTSIM_NULL_ARGUMENT;
    return nullptr;
  }
  SlotT* s = reinterpret_cast<SlotT*>(&storage->opaque);
  if (s->magic != kMagic) {
    status = ATTSIM_NOT_INITIALISED;
    return nullptr;
  }
  status = ATTSIM_OK;
  return s;
}

template <typename T> attsim_status step(typename Api<T>::Storage* storage, std::uint32_t n) {
  attsim_status st;
  Slot<T>* s = ready<typename Api<T>::Storage, Slot<T>>(storage, st);
  return s == nullptr ? st : to_c(s->sim.step(n));
}

// Calls f(sim) on an initialised simulator after checking the output pointer.
template <typename T, typename Out, typename F>
attsim_status read(const typename Api<T>::Storage* storage, const Out* out, F f) {
  attsim_status st;
  const Slot<T>* s = ready<const typename Api<T>::Storage, const Slot<T>>(storage, st);
  if (s == nullptr) return st;
  if (out == nullptr) return ATTSIM_NULL_ARGUMENT;
  return f(s->sim);
}

// The standard torques of telemetry tt into out; ATTSIM_NON_FINITE_STATE (nothing written) on overflow.
template <typename T, typename Telemetry, typename Out> attsim_status torques_out(const Telemetry& tt, Out& out) {
  for (const attsim::Vec3<T>& v : tt.each)
    if (!attsim::all_finite(v)) return ATTSIM_NON_FINITE_STATE;
  if (!attsim::all_finite(tt.total)) return ATTSIM_NON_FINITE_STATE;
  copy3<T>(tt.template of<attsim::GravityGradient<T>>(), out.gravity_gradient);
  copy3<T>(tt.template of<attsim::PermanentDipole<T>>(), out.magnet);
  copy3<T>(tt.template of<attsim::InducedMagnetization<T>>(), out.shell);
  copy3<T>(tt.template of<attsim::AerodynamicDrag<T>>(), out.aero);
  copy3<T>(tt.total, out.total);
  return ATTSIM_OK;
}


}  // namespace attsim::c_api
