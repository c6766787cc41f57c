#include "aero/wing_strip.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "aero/airloads_generic.hpp"

namespace ff::aero {

namespace {
void require_positive_input(double v, const char* what) {
  if (!std::isfinite(v) || v <= 0.0)
    throw std::invalid_argument(std::string("wing strip: ") + what + " must be finite and > 0, found " +
                                std::to_string(v));
}
}  // namespace

WingStripLoads wing_strip_loads(const WingStripSection& s, const WingStripMotion& m) {
  require_positive_input(s.chord, "chord");
  require_positive_input(s.length, "length");
  require_positive_input(m.density, "density");
  if (!std::isfinite(m.airspeed) || !std::isfinite(m.wing_alpha) || !std::isfinite(m.beam_rate) ||
      !std::isfinite(m.chord_rate) || !std::isfinite(m.torsion) || !std::isfinite(m.torsion_rate))
    throw std::invalid_argument("wing strip: airspeed, wing angle of attack and wing motion must be finite");

  generic::WingMotion<double> mm;
  mm.airspeed = m.airspeed;
  mm.beam_rate = m.beam_rate;
  mm.chord_rate = m.chord_rate;
  mm.torsion = m.torsion;
  mm.torsion_rate = m.torsion_rate;
  mm.wing_alpha = m.wing_alpha;
  mm.density = m.density;
  const generic::WingLoads<double> g = generic::wing_strip_loads(s, mm);
  WingStripLoads r;
  r.v_P = g.v_P;
  r.v_T = g.v_T;
  r.inflow_angle = g.inflow_angle;
  r.alpha = g.alpha;
  r.speed = g.speed;
  r.cl = g.cl;
  r.cd = g.cd;
  r.lift = g.lift;
  r.drag = g.drag;
  r.thrust = g.thrust;
  r.inplane = g.inplane;
  r.pitching = g.pitching;
  return r;
}

}  // namespace ff::aero
