// attsim/equilibria/maps.hpp — paper 2's figures recomputed with the numeric finder.
//
// Fig. 4: the number of equilibria of the axisymmetric satellite over the (m, n) plane (16 inside the
// astroid m^(2/3) + n^(2/3) = 1, 12 up to m^(2/3) + n^(2/3) = 3^(2/3), 8 outside). Figs. 5–23: a11 of every
// equilibrium against n at fixed m, with the branches meeting the sufficient condition marked. Both use
// axisymmetric_satellite(m, n) and count what find_equilibria returns; nothing is drawn from the formulas
// (the conditions of paper 2 are evaluated alongside, for comparison).
// Grid points sit at cell centres, so the degenerate line n = 0 (h along the symmetry axis) is not sampled
// when the cell count across it is even.
#pragma once

#include <string>
#include <vector>

#include "attsim/equilibria/finder.hpp"

namespace attsim::equilibria {

/// The finder settings used for the maps (fewer first-round starts than a single analysis; the Morse
/// check still doubles them where it fails).
FinderOptions map_finder_options();

struct CountMapOptions {
  double m_min = -4.0, m_max = 4.0;  //!< [-] range of m
  double n_min = -4.0, n_max = 4.0;  //!< [-] range of n
  int m_cells = 64, n_cells = 64;    //!< [-] grid resolution (cell centres are sampled)
  FinderOptions finder = map_finder_options();  //!< finder settings per cell
};

/// One grid cell of the count map.
struct CountCell {
  double m = 0.0, n = 0.0;         //!< [-] cell centre
  int count = 0;                   //!< [-] isolated equilibria found
  int degenerate_sets = 0;         //!< [-] non-isolated families found (0 off the line n = 0)
  bool morse_check_passed = false; //!< the finder's completeness check
};

/// The count over the grid, row by row (n outer, m inner). Throws EquilibriaError on a bad range.
std::vector<CountCell> count_map(const CountMapOptions& options);

struct BranchOptions {
  double m = 0.25;                  //!< [-] paper 2's m
  double n_min = -6.0, n_max = 6.0; //!< [-] range of n
  int samples = 480;                //!< [-] values of n (cell centres of the range)
  FinderOptions finder = map_finder_options();  //!< finder settings per n
};

/// One equilibrium at one n, with the branch it continues.
struct BranchPoint {
  double n = 0.0;                  //!< [-]
  int branch = 0;                  //!< [-] continuation label: same label, same branch from one n to the next
  int case_id = 0;                 //!< [-] paper 2's case (1: a21 = 0, 2: a31 = 0; 0 neither)
  bool paper_condition = false;    //!< paper 2's (27)/(30) as printed, at this a11
  bool rederived_condition = false;  //!< the re-derived positive-definiteness condition (axisymmetric.hpp)
  Equilibrium equilibrium;         //!< the equilibrium as found
};

/// Every equilibrium at every n, branches labelled by continuity of C_OB. Throws EquilibriaError on a bad range.
std::vector<BranchPoint> branches(const BranchOptions& options);

/// A value of n where the number of equilibria changes at fixed m (a fold: two pairs merge and vanish).
struct Bifurcation {
  double n = 0.0;         //!< [-] located by bisection on the numeric count to `tolerance`
  int case_id = 0;        //!< [-] paper 2's case that loses equilibria (0 if both or neither)
  int count_inner = 0;    //!< [-] equilibria on the side nearer n = 0
  int count_outer = 0;    //!< [-] equilibria on the far side
};

/// Every count change between neighbouring samples of `points` (from branches(options)), refined by bisection.
std::vector<Bifurcation> bifurcations(const BranchOptions& options, const std::vector<BranchPoint>& points,
                                      double tolerance = 1e-7);

}  // namespace attsim::equilibria
