#include "lb_mbb_options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "channel_flow_estimate.h"
#include "input_error.h"

namespace lbdem {

namespace {

// Every keyword the parser knows, in the order of the doc page's table.
const char* const keywords[] = {
    "dx", "rho", "nu", "tau", "dt", "lattice_speed", "gradP", "force", "lattice", "collision", "magic", "subcycle",
    "contact_steps", "contact_velocity", "contact_material", "adaptive", "mach_limit", "thermo", "coupling", "refill",
    "exchange", "particle_boundary", "force_average", "lubrication", "lub_cutoff", "lub_min_gap", "lub_pairs",
    "gravity", "fluid_weight", "wall_velocity", "frame_velocity", "init_flow", "gauge_pressure", "fields",
    "fields_dir", "fields_units", "threads", "mass_correction", "checkpoint", "checkpoint_file",
    "restart_from"};

bool known(const std::string& key) {
  for (const char* k : keywords)
    if (key == k) return true;
  return false;
}

}  // namespace

std::vector<std::string> lb_mbb_keywords() { return {std::begin(keywords), std::end(keywords)}; }

namespace {

std::string keyword_list() {
  std::string list;
  for (const char* k : keywords) list += std::string(list.empty() ? "" : ", ") + k;
  return list;
}

[[noreturn]] void fail(const std::string& message) { throw InputError(message); }

std::string quoted(const std::string& s) { return "'" + s + "'"; }

double parse_number(const std::string& keyword, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v))
    fail("keyword " + quoted(keyword) + " needs a number, got " + quoted(text));
  return v;
}

long parse_integer(const std::string& keyword, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    fail("keyword " + quoted(keyword) + " needs an integer, got " + quoted(text));
  return v;
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

bool yes_no(const std::string& keyword, const std::string& text) {
  if (text == "yes") return true;
  if (text == "no") return false;
  fail("keyword " + quoted(keyword) + " takes yes or no, got " + quoted(text));
}

double positive(const std::string& keyword, const std::string& text, const char* unit) {
  const double v = parse_number(keyword, text);
  if (!(v > 0.0)) fail(keyword + " = " + text + " must be > 0 " + unit);
  return v;
}

}  // namespace

LbMbbOptions parse_lb_mbb_options(const std::vector<std::string>& words) {
  LbMbbOptions o;
  std::set<std::string> seen;
  bool magic_given = false;
  double gradP_value = 0.0;

  std::size_t i = 0;
  while (i < words.size()) {
    const std::string& key = words[i];
    // How many values each keyword takes; anything else is unknown.
    int count = 1;
    if (key == "force" || key == "gravity" || key == "frame_velocity") count = 3;
    else if (key == "contact_material" || key == "lattice_speed") count = 2;
    else if (key == "wall_velocity") count = 4;
    else if (!known(key))
      fail("unknown keyword " + quoted(key) + " (keywords: " + keyword_list() + ")");
    if (!seen.insert(key).second && key != "wall_velocity")
      fail("keyword " + quoted(key) + " is given twice (" + key + " " +
           (i + 1 < words.size() ? words[i + 1] : std::string("...")) + " repeats an earlier one)");
    if (words.size() - i - 1 < std::size_t(count)) {
      std::ostringstream m;
      m << "keyword " << quoted(key) << " needs " << count << (count == 1 ? " value" : " values")
        << ", got " << words.size() - i - 1;
      fail(m.str());
    }
    const std::string& v = words[i + 1];

    if (key == "dx") o.dx = positive(key, v, "[m]");
    else if (key == "rho") o.rho = positive(key, v, "[kg/m^3]");
    else if (key == "nu") o.nu = positive(key, v, "[m^2/s]");
    else if (key == "dt") o.dt = positive(key, v, "[s]");
    else if (key == "tau") {
      const double tau = parse_number(key, v);
      if (!(tau > 0.5))
        fail("tau = " + v + " must be > 1/2: the lattice viscosity nu_lattice = (tau - 1/2)/3 "
             "must be positive");
      o.tau = tau;
    } else if (key == "gradP") {
      o.drive = LbMbbOptions::Drive::PressureGradient;
      gradP_value = parse_number(key, v);
      if (!seen.count("force")) o.force = {gradP_value, 0.0, 0.0};
    } else if (key == "force") {
      o.drive = LbMbbOptions::Drive::ForceDensity;
      for (int a = 0; a < 3; ++a) o.force[a] = parse_number(key, words[i + 1 + a]);
    } else if (key == "lattice") {
      if (v == "D2Q9" || v == "d2q9") o.stencil = lbm::Stencil::D2Q9;
      else if (v == "D3Q19" || v == "d3q19") o.stencil = lbm::Stencil::D3Q19;
      else fail("lattice " + quoted(v) + " is not known (D2Q9 or D3Q19)");
    } else if (key == "collision") {
      if (v == "bgk") o.collision = lbm::Collision::BGK;
      else if (v == "trt") o.collision = lbm::Collision::TRT;
      else fail("collision " + quoted(v) + " is not known (bgk or trt)");
    } else if (key == "magic") {
      o.magic = positive(key, v, "(TRT magic parameter Lambda)");
      magic_given = true;
    } else if (key == "subcycle" && v == "auto") {
      o.subcycle_auto = true;
    } else if (key == "subcycle") {
      const long n = parse_integer(key, v);
      if (n < 1 || n > 1000000) fail("subcycle = " + v + " must be an integer from 1 to 1000000 (DEM steps per LBM step)");
      o.subcycle = int(n);
    } else if (key == "mach_limit") {
      o.mach_limit = positive(key, v, "(lattice Mach number |u|/c_s)");
    } else if (key == "thermo") {
      const long n = parse_integer(key, v);
      if (n < 0) fail("thermo = " + v + " must be >= 0 (LBM steps between progress lines; 0 = none)");
      o.thermo = n;
    } else if (key == "coupling") {
      if (v == "mbb") o.coupling = LbMbbOptions::Coupling::BounceBack;
      else if (v == "psm") o.coupling = LbMbbOptions::Coupling::PartiallySaturated;
      else fail("coupling " + quoted(v) + " is not known (mbb: modified bounce-back, or psm: partially saturated cells)");
    } else if (key == "refill") {
      if (v == "eq") o.refill = lbm::RefillMethod::Equilibrium;
      else if (v == "eq_neq") o.refill = lbm::RefillMethod::EquilibriumNonEquilibrium;
      else fail("refill " + quoted(v) + " is not known (eq or eq_neq)");
    } else if (key == "particle_boundary") {
      if (v == "halfway") o.particle_boundary = lbm::ParticleBoundary::HalfWay;
      else if (v == "linear") o.particle_boundary = lbm::ParticleBoundary::Linear;
      else fail("particle_boundary " + quoted(v) + " is not known (halfway or linear)");
    } else if (key == "exchange") {
      if (v == "standard") o.exchange = lbm::MomentumExchange::Standard;
      else if (v == "galilean") o.exchange = lbm::MomentumExchange::GalileanInvariant;
      else fail("exchange " + quoted(v) + " is not known (standard or galilean)");
    } else if (key == "force_average") {
      o.force_average = yes_no(key, v);
    } else if (key == "lubrication") {
      o.lubrication = yes_no(key, v);
    } else if (key == "lub_cutoff") {
      o.lub_cutoff = positive(key, v, "[dx] (lubrication cut-off gap)");
    } else if (key == "lub_min_gap") {
      o.lub_min_gap = positive(key, v, "[dx] (smallest gap of the lubrication law)");
    } else if (key == "wall_velocity") {
      static const char* const faces[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
      int face = -1;
      for (int f = 0; f < 6; ++f)
        if (v == faces[f]) face = f;
      if (face < 0) fail("wall_velocity face " + quoted(v) + " is not known (xlo, xhi, ylo, yhi, zlo, zhi)");
      if (o.wall_velocity[std::size_t(face)]) fail("wall_velocity for face " + quoted(v) + " is given twice");
      std::array<double, 3> u;
      for (int a = 0; a < 3; ++a) u[a] = parse_number(key, words[i + 2 + a]);
      if (u[face / 2] != 0.0)
        fail("wall_velocity " + v + " has a component normal to the wall (" + number_text(u[face / 2]) +
             " m/s): walls may only slide");
      o.wall_velocity[std::size_t(face)] = u;
    } else if (key == "init_flow") {
      if (v == "rest") o.init_flow = InitialFlow::Rest;
      else if (v == "couette") o.init_flow = InitialFlow::Couette;
      else if (v == "poiseuille") o.init_flow = InitialFlow::Poiseuille;
      else fail("init_flow " + quoted(v) + " is not known (rest, couette or poiseuille)");
    } else if (key == "gauge_pressure") {
      o.gauge_pressure = yes_no(key, v);
    } else if (key == "lub_pairs") {
      o.lub_pairs = yes_no(key, v);
    } else if (key == "adaptive") {
      o.adaptive = yes_no(key, v);
    } else if (key == "fluid_weight") {
      o.fluid_weight = yes_no(key, v);
    } else if (key == "contact_steps") {
      const long n = parse_integer(key, v);
      if (n < 1 || n > 100000) fail("contact_steps = " + v + " must be an integer from 1 to 100000 (DEM steps per Hertz contact)");
      o.contact_steps = int(n);
    } else if (key == "contact_velocity") {
      o.contact_velocity = positive(key, v, "[m/s] (impact velocity of the Hertz contact time)");
    } else if (key == "lattice_speed") {
      const double u = positive(key, v, "(cells per LBM step)");
      const double U = positive(key, words[i + 2], "[m/s] (the velocity scale)");
      o.lattice_speed = std::array<double, 2>{u, U};
    } else if (key == "contact_material") {
      const double E = positive(key, v, "[Pa] (Young's modulus of the particles)");
      const double poisson = parse_number(key, words[i + 2]);
      if (!(poisson > -1.0 && poisson < 0.5))
        fail("contact_material Poisson's ratio = " + words[i + 2] + " must lie in (-1, 0.5)");
      o.contact_material = HertzMaterial{E, poisson};
    } else if (key == "fields") {
      const long n = parse_integer(key, v);
      if (n < 0) fail("fields = " + v + " must be >= 0 (LBM steps between field outputs; 0 = none)");
      o.fields_every = n;
    } else if (key == "fields_dir") {
      if (v.empty()) fail("fields_dir needs a folder name");
      o.fields_dir = v;
    } else if (key == "fields_units") {
      if (v != "si" && v != "lattice" && v != "both")
        fail("fields_units " + quoted(v) + " is not known (si, lattice or both)");
      o.fields_units = v;
    } else if (key == "checkpoint") {
      const long n = parse_integer(key, v);
      if (n < 0) fail("checkpoint = " + v + " must be >= 0 (LBM steps between checkpoints; 0 = none)");
      o.checkpoint_every = n;
    } else if (key == "checkpoint_file") {
      if (v.empty()) fail("checkpoint_file needs a file name");
      o.checkpoint_file = v;
    } else if (key == "restart_from") {
      if (v.empty()) fail("restart_from needs a file name");
      o.restart_from = v;
    } else if (key == "gravity") {
      for (int a = 0; a < 3; ++a) o.gravity[a] = parse_number(key, words[i + 1 + a]);
    } else if (key == "frame_velocity") {
      for (int a = 0; a < 3; ++a) o.frame_velocity[a] = parse_number(key, words[i + 1 + a]);
    } else if (key == "mass_correction") {
      const long n = parse_integer(key, v);
      if (n < 0) fail("mass_correction = " + v + " must be >= 0 (LBM steps between corrections; 0: none)");
      o.mass_correction = n;
    } else if (key == "threads") {
      const long n = parse_integer(key, v);
      if (n < 0 || n > 4096) fail("threads = " + v + " must be between 0 and 4096 (0: the OpenMP default)");
      o.threads = int(n);
    }
    i += 1 + count;
  }

  for (const char* required : {"dx", "rho", "nu"})
    if (!seen.count(required)) fail(std::string("missing keyword '") + required + "'");
  if (o.tau && o.dt)
    fail("give either tau or dt, not both (got tau " + number_text(*o.tau) + " and dt " +
         number_text(*o.dt) + ")");
  if (o.lattice_speed && (o.tau || o.dt))
    fail("give one of tau, dt and lattice_speed (got lattice_speed " + number_text((*o.lattice_speed)[0]) + " " +
         number_text((*o.lattice_speed)[1]) + " and " +
         (o.tau ? "tau " + number_text(*o.tau) : "dt " + number_text(*o.dt)) + ")");
  if (o.lattice_speed) {
    // A lattice speed at or above the Mach limit would stop the run at its
    // first step; said here, in the keyword's terms.
    const double u = (*o.lattice_speed)[0], mach = lattice_mach(u);
    if (!(mach <= o.mach_limit)) {
      std::ostringstream m;
      m.precision(3);
      m << "lattice_speed " << u << " is Mach " << mach << " (u / c_s, c_s = 1/sqrt 3), above mach_limit = "
        << o.mach_limit << ": choose a smaller lattice speed";
      fail(m.str());
    }
    o.dt = u * o.dx / (*o.lattice_speed)[1];
  }
  if (!o.tau && !o.dt)
    fail("missing keyword 'tau', 'dt' or 'lattice_speed' (the LBM time step follows from any one)");
  if (seen.count("gradP") && seen.count("force"))
    fail("give either gradP or force, not both (got gradP " + number_text(gradP_value) + " and force " +
         number_text(o.force[0]) + " " + number_text(o.force[1]) + " " + number_text(o.force[2]) + ")");

  if (o.lub_min_gap >= o.lub_cutoff)
    fail("lub_min_gap = " + number_text(o.lub_min_gap) + " must be below lub_cutoff = " +
         number_text(o.lub_cutoff));
  // Kept, so that one deck runs either coupling by one keyword; the fix
  // says they have no effect.
  for (const char* mbb_only : {"refill", "exchange", "particle_boundary", "gauge_pressure"})
    if (seen.count(mbb_only)) o.bounce_back_keywords.push_back(mbb_only);
  if (magic_given && o.collision != lbm::Collision::TRT)
    fail("keyword 'magic' (= " + number_text(o.magic) + ") is a TRT parameter: it needs 'collision trt'");
  return o;
}

}  // namespace lbdem
