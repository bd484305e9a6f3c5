// scenario.hpp — one simulation scenario: the simulator parameters plus the run settings (contract 1).
//
// Units are the firmware's (SI, radians) in `params`; `form` remembers which of the alternative keys a
// file used (altitude or radius, angles or quaternion, relative or absolute rate, the shell's form) and
// their values as written, so that a scenario prints back the way it was read.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "attsim/field/igrf_field.hpp"
#include "attsim/sim/simulator_params.hpp"
#include "attsim/torques/eddy_current_damping.hpp"
#include "attsim/torques/hysteresis_rods.hpp"

namespace attsim::host {

/// The scalar the firmware runs in.
enum class Scalar { float32, float64 };

/// "float" or "double".
const char* scalar_name(Scalar s) noexcept;

/// The [run] table: how long, how often to report, in which scalar (the step is params.dt).
struct RunSettings {
  double duration = 0.0;              //!< [s] total simulated time, a whole multiple of output_every
  double output_every = 0.0;          //!< [s] report interval, a whole multiple of the step
  Scalar scalar = Scalar::float64;    //!< scalar of the firmware run
};

/// How the initial attitude was written.
enum class AttitudeForm { angles_deg, quaternion };
/// How the initial rate was written.
enum class RateForm { relative, absolute };
/// How the induced magnetization was written.
enum class ShellForm { k_axis, permeability_volume_axis, susceptibility };

/// How the eddy-current damping was written.
enum class EddyForm { coefficient, tensor };

/// Most hysteresis rods a scenario holds (the passive-magnetic model set's capacity).
inline constexpr int kMaxRods = default_rod_capacity;

/// The dissipative magnetic models of a scenario (the passive-magnetic set's models past the standard four).
struct PassiveMagnetics {
  HysteresisRods<double, kMaxRods> rods;  //!< [[torques.hysteresis_rod]]; enabled when there is one
  EddyCurrentDamping<double> eddy;        //!< [torques.eddy_current]
  /// True when a model of the passive-magnetic set past the standard four is on.
  bool any() const noexcept { return (rods.enabled && rods.count > 0) || eddy.enabled; }
};

/// Which geomagnetic field the dynamics use ([field] model).
enum class FieldModel { dipole, igrf };

/// "dipole" or "igrf".
const char* field_model_name(FieldModel m) noexcept;

/// Highest IGRF degree a scenario may ask for (the host runs IgrfField<T, 13>, truncated at `degree`).
inline constexpr int kMaxIgrfDegree = 13;

/// The field of the dynamics and what IGRF needs beyond the circular orbit (docs/field.md).
struct GeoField {
  FieldModel model = FieldModel::dipole;  //!< [field] model ("dipole" when absent)
  int degree = kMaxIgrfDegree;            //!< [field] degree, 1..13 (IGRF only)
  bool degree_given = false;              //!< `degree` was in the file (printed back then)
  double raan_deg = 0.0;                  //!< [deg] orbit.raan_deg as written (optional, 0)
  bool raan_given = false;                //!< orbit.raan_deg was in the file
  std::string epoch;                      //!< run.epoch as written (ISO 8601 UTC), "" when absent
  IgrfFieldParams<double> igrf;           //!< Ω [rad], decimal year, ERA at t = 0 [rad], degree
  bool is_igrf() const noexcept { return model == FieldModel::igrf; }  //!< the IGRF policy runs
};

/// The optional [settle] table (attsim settle); absent entries take the defaults of the analysis.
struct SettleSettings {
  bool has_body_axis = false;              //!< body_axis given (default: the magnet's direction)
  std::array<double, 3> body_axis{0, 0, 1};  //!< [-] body axes
  bool target_is_field = true;             //!< target = "field" (default) or a vector in O
  std::array<double, 3> target_O{0, 0, 1};   //!< [-] orbital axes, when !target_is_field
  double threshold_deg = 10.0;             //!< [deg]
  bool has_window = false;                 //!< window given (default: one orbital period)
  double window_s = 0.0;                   //!< [s]
  bool present = false;                    //!< the table was in the file (printed back then)
};

/// The alternatives a file chose and their values as written.
struct ScenarioForm {
  bool orbit_by_altitude = true;                    //!< `altitude` (else `radius`)
  double orbit_value = 0.0;                         //!< [m] altitude or radius as written
  double inclination_deg = 0.0;                     //!< [deg] as written
  double arg_latitude_deg = 0.0;                    //!< [deg] as written
  AttitudeForm attitude = AttitudeForm::angles_deg; //!< `angles_deg` or `quaternion`
  std::array<double, 3> angles_deg{};               //!< [deg] pitch, yaw, roll, when angles_deg
  RateForm rate = RateForm::relative;               //!< `rate_rel` or `rate_abs`
  std::array<double, 3> rate_value{};               //!< [rad/s] as written (omega_BO_B or omega_BN_B)
  ShellForm shell = ShellForm::k_axis;              //!< which [torques.shell] keys were given
  double shell_k = 0.0;                             //!< [A m^2/T] k, when k_axis
  double shell_relative_permeability = 1.0;         //!< [-] μ_r, when permeability_volume_axis
  double shell_volume = 0.0;                        //!< [m^3] V, when permeability_volume_axis
  std::array<double, 3> shell_axis{};               //!< [-] axis as written (not normalised)
  EddyForm eddy = EddyForm::coefficient;            //!< `coefficient` or `tensor`
  double eddy_coefficient = 0.0;                    //!< [S m^4] as written, when coefficient
  bool eddy_present = false;                        //!< [torques.eddy_current] was in the file
};

/// A complete scenario.
struct Scenario {
  SimulatorParams<double> params;  //!< firmware parameters, SI (params.dt is [run] step)
  RunSettings run;                 //!< [run]
  PassiveMagnetics passive;        //!< hysteresis rods and eddy currents (the passive-magnetic set)
  GeoField field;                  //!< [field] model, orbit.raan_deg, run.epoch
  SettleSettings settle;           //!< [settle]
  ScenarioForm form;               //!< how the file wrote its alternatives
  std::string source;              //!< file name, or "<default>"
};

/// Number of steps in the run (duration / step, validated to be whole by the loader).
std::uint64_t total_steps(const Scenario& s) noexcept;

/// Number of steps between reports (output_every / step).
std::uint64_t steps_per_output(const Scenario& s) noexcept;

/// The built-in default scenario (host/src/default_satellite.hpp's values).
Scenario default_scenario();

}  // namespace attsim::host
