#include "solver/simulation.hpp"

#include <algorithm>
#include <limits>
#include <array>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <memory>
#include <ostream>
#include <vector>
#include <filesystem>

#include <omp.h>
#include <unistd.h>

#include "solver/field_output.hpp"
#include "solver/results_folder.hpp"
#include "solver/two_scale_system.hpp"

namespace solver {
namespace {

using Clock = std::chrono::steady_clock;

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

File open_csv(const std::string& folder, const char* name, const char* header) {
  File f(std::fopen((std::filesystem::path(folder) / name).c_str(), "w"));
  if (f) {
    std::fprintf(f.get(), "%s\n", header);
    std::fflush(f.get());
  }
  return f;
}

// Output at fixed intervals: due() is true once per interval crossed, and at the run's last step
// (`last`) unless that very time was written: a history ends with the end of the run.
struct Schedule {
  double interval = 0.0, next = 0.0, written = -std::numeric_limits<double>::infinity();
  bool due(double t, bool last = false) {
    if (interval <= 0.0 || (t < next - 1e-9 * interval && !(last && t > written))) return false;
    while (next <= t + 1e-9 * interval) next += interval;
    written = t;
    return true;
  }
};

std::string duration(double seconds) {
  char buffer[32];
  if (seconds < 60) std::snprintf(buffer, sizeof buffer, "%.1fs", seconds);
  else if (seconds < 3600) std::snprintf(buffer, sizeof buffer, "%dm%02ds", int(seconds) / 60, int(seconds) % 60);
  else std::snprintf(buffer, sizeof buffer, "%dh%02dm", int(seconds) / 3600, (int(seconds) % 3600) / 60);
  return buffer;
}

// "shell 12 (part 3)", "solid 7 (part 2)" or "particle at node 40 (part 5)" for an element in
// the numbering of Domain::stable_time_step: shells first, then solids, then particles.
std::string describe_element(const Model& model, const SpgParticles* particles, int element) {
  const auto e = static_cast<std::size_t>(std::max(element, 0));
  const std::size_t elements = model.n_shells() + model.n_solids();
  if (e >= elements) {
    const std::size_t p = e - elements;
    if (!particles || p >= particles->size()) return "no element";
    return "particle at node " + std::to_string(model.node_id[static_cast<std::size_t>(particles->nodes()[p])]) + " (part " +
           std::to_string(model.parts[static_cast<std::size_t>(particles->part(p))].id) + ")";
  }
  const bool shell = e < model.n_shells();
  const std::size_t i = shell ? e : e - model.n_shells();
  const Part& part = model.parts[static_cast<std::size_t>(shell ? model.shell_part[i] : model.solid_part[i])];
  return std::string(shell ? "shell " : "solid ") + std::to_string(shell ? model.shell_id[i] : model.solid_id[i]) + " (part " +
         std::to_string(part.id) + ")";
}

// A meso domain by its id and size, its couplings and their points.
// What set the step: an element of the macro model, or the subcycle ratio allowed to a meso domain.
std::string describe_controlling(const TwoScaleSystem& system, int controlling) {
  if (controlling < 0)
    return "meso domain " + std::to_string(system.statistics()[static_cast<std::size_t>(-1 - controlling)].id) +
           "'s stable step times the subcycle ratio allowed (NSMAX / NSFIX)";
  return describe_element(system.macro_model(), &system.macro().particles(), controlling);
}

void write_meso_summary(std::FILE* log, TwoScaleSystem& system) {
  const TwoScaleModel& split = system.split();
  const std::vector<MesoDomainStatistics> statistics = system.statistics();
  for (std::size_t d = 0; d < system.n_meso(); ++d) {
    const Model& m = split.meso[d].model;
    std::fprintf(log, "  meso domain %lld: %zu nodes, %zu solids, TSSFM %.3g, on rank %d", static_cast<long long>(statistics[d].id),
                 m.n_nodes(), m.n_solids(), m.time_step_scale, statistics[d].rank);
    if (system.local(d)) {
      Domain& domain = system.meso_domain(d);  // its stable step is computed, not stored
      std::fprintf(log, ": %zu particles, mass %.6g (coupling points' moved to the shells), stable step %.6g", domain.particles().size(),
                   domain.total_mass(), domain.stable_time_step());
    }
    std::fprintf(log, "\n");
  }
  for (const ShellCoupling& c : system.couplings())
    std::fprintf(log, "  coupling %lld: meso domain %lld, %zu points slaved to shells, their mass moved to the host nodes\n",
                 static_cast<long long>(c.id()), static_cast<long long>(statistics[static_cast<std::size_t>(c.domain())].id),
                 c.points().size());
  if (system.coupling_step() < std::numeric_limits<double>::infinity())
    std::fprintf(log, "  macro step bound from the coupling points' stiffness at their host nodes: %.6g (before TSSFAC)\n",
                 system.coupling_step());
}

void write_particles_summary(std::FILE* log, const Model& model, const SpgParticles& particles) {
  if (particles.empty()) return;
  int particle = -1;
  const double step = particles.stable_time_step({}, &particle);
  std::fprintf(log, "  SPG particles %zu (MC-SPG), %.1f neighbours on average, %zu without a regular moment matrix;"
               " smallest particle step %.6g (before TSSFAC, particles alone), %s\n",
               particles.size(), particles.mean_neighbours(), particles.n_failed(), step,
               describe_element(model, &particles, static_cast<int>(model.n_shells() + model.n_solids()) + particle).c_str());
}

// Each part's mass at the start, from its elements (rho t A, rho V), whichever domain holds it.
std::vector<double> part_masses(const Model& model) {
  std::vector<double> mass(model.parts.size(), 0.0);
  for (std::size_t e = 0; e < model.n_shells(); ++e) mass[static_cast<std::size_t>(model.shell_part[e])] += shell_element_mass(model, e);
  for (std::size_t e = 0; e < model.n_solids(); ++e) mass[static_cast<std::size_t>(model.solid_part[e])] += solid_element_mass(model, e);
  return mass;
}

void write_summary(std::FILE* log, const Model& model, TwoScaleSystem& system) {
  const Domain& domain = system.macro();
  const std::vector<double> part_mass = part_masses(model);
  std::fprintf(log, "model: %s\n", model.title.c_str());
  std::fprintf(log, "  nodes %zu, shells %zu, solids %zu, parts %zu, materials %zu, prescribed motions %zu\n",
               model.n_nodes(), model.n_shells(), model.n_solids(), model.parts.size(), model.materials.size(),
               model.prescribed.size());
  std::fprintf(log, "  total mass %.6g\n", system.total_mass());
  for (std::size_t c = 0; c < model.contacts.size(); ++c)
    std::fprintf(log, "  contact %zu (automatic %s): %zu + %zu parts, friction %.3g/%.3g\n", c + 1,
                 model.contacts[c].second_parts.empty() ? "single surface" : "surface to surface", model.contacts[c].parts.size(),
                 model.contacts[c].second_parts.size(), model.contacts[c].static_friction, model.contacts[c].dynamic_friction);
  for (std::size_t p = 0; p < model.parts.size(); ++p)
    std::fprintf(log, "  part %lld '%s': mass %.6g\n", static_cast<long long>(model.parts[p].id),
                 model.parts[p].heading.c_str(), part_mass[p]);
  write_meso_summary(log, system);
  int controlling = -1;
  const double dt = system.stable_time_step(&controlling);
  std::fprintf(log, "  initial time step %.6g (TSSFAC %.3g applied), set by %s\n", dt, model.time_step_scale,
               describe_controlling(system, controlling).c_str());
  // The smallest element steps: where a mesh would gain most from a coarser element.
  std::vector<std::pair<double, std::size_t>> steps;
  std::vector<MaterialLaw> laws;
  for (const Material& material : model.materials) laws.push_back(material_law(material));
  for (std::size_t e = 0; e < model.n_shells(); ++e) {
    std::array<Vec3, 4> x;
    for (std::size_t k = 0; k < 4; ++k) x[k] = model.position[static_cast<std::size_t>(model.shell_nodes[e][k])];
    const Part& part = model.parts[static_cast<std::size_t>(model.shell_part[e])];
    steps.emplace_back(shell_bt_time_step(x, laws[static_cast<std::size_t>(part.material)]), e);
  }
  for (std::size_t e = 0; e < model.n_solids(); ++e) {
    std::array<Vec3, 8> x;
    for (std::size_t k = 0; k < 8; ++k) x[k] = model.position[static_cast<std::size_t>(model.solid_nodes[e][k])];
    const Part& part = model.parts[static_cast<std::size_t>(model.solid_part[e])];
    if (part.spg_section >= 0) continue;  // its nodes are particles: reported below
    steps.emplace_back(hex_time_step(x, hex_volume(x), laws[static_cast<std::size_t>(part.material)],
                                     model.solid_sections[static_cast<std::size_t>(part.solid_section)], 0.0),
                       model.n_shells() + e);
  }
  // Per part: its smallest element step (rigid parts have none: their elements set no step).
  std::vector<std::pair<double, std::size_t>> per_part(model.parts.size(), {std::numeric_limits<double>::infinity(), 0});
  for (const auto& [step, e] : steps) {
    const int part = e < model.n_shells() ? model.shell_part[e] : model.solid_part[e - model.n_shells()];
    auto& smallest = per_part[static_cast<std::size_t>(part)];
    if (step < smallest.first) smallest = {step, e};
  }
  for (std::size_t p = 0; p < model.parts.size(); ++p) {
    if (per_part[p].first == std::numeric_limits<double>::infinity()) continue;
    const bool rigid = model.material_rigid[static_cast<std::size_t>(model.parts[p].material)];
    std::fprintf(log, "  part %lld: smallest element step %.6g (before TSSFAC), %s%s\n", static_cast<long long>(model.parts[p].id),
                 per_part[p].first, describe_element(model, nullptr, static_cast<int>(per_part[p].second)).c_str(),
                 rigid ? "; rigid, does not limit the step" : "");
  }
  write_particles_summary(log, system.macro_model(), domain.particles());
  for (std::size_t d = 0; d < system.n_meso(); ++d)
    if (system.local(d)) write_particles_summary(log, system.split().meso[d].model, system.meso_domain(d).particles());
  const std::size_t shown = std::min<std::size_t>(5, steps.size());
  std::partial_sort(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(shown), steps.end());
  for (std::size_t i = 0; i < shown; ++i)
    std::fprintf(log, "  element step %.6g (before TSSFAC): %s\n", steps[i].first,
                 describe_element(model, nullptr, static_cast<int>(steps[i].second)).c_str());
  std::fflush(log);
}

// Field output per domain this process advances: fields.xdmf for the macro domain (the whole
// model in a single-scale run, rank 0), fields_meso_<id>.xdmf for each meso domain.
class Fields {
 public:
  Fields(const std::string& folder, const TwoScaleSystem& system, bool macro) : system_(system), macro_(macro) {
    if (macro) outputs_.push_back(std::make_unique<FieldOutput>(folder, system.macro_model(), system.macro().particles()));
    const std::vector<MesoDomainStatistics> statistics = system.statistics();
    for (std::size_t d = 0; d < system.n_meso(); ++d)
      if (system.local(d))
        outputs_.push_back(std::make_unique<FieldOutput>(folder, system.split().meso[d].model, system.meso_domain(d).particles(),
                                                         "fields_meso_" + std::to_string(statistics[d].id)));
  }
  void write(double time) {
    std::size_t k = 0;
    if (macro_) outputs_[k++]->write_frame(time, system_.macro());
    for (std::size_t d = 0; d < system_.n_meso(); ++d)
      if (system_.local(d)) outputs_[k++]->write_frame(time, system_.meso_domain(d));
  }
  [[nodiscard]] bool finite() const {
    for (std::size_t d = 0; d < system_.n_meso(); ++d)
      if (system_.local(d) && !system_.meso_domain(d).all_finite()) return false;
    return !macro_ || system_.macro().all_finite();
  }

 private:
  const TwoScaleSystem& system_;
  bool macro_;
  std::vector<std::unique_ptr<FieldOutput>> outputs_;
};

void write_end_log(std::FILE* log, const Model& model, const TwoScaleSystem& system, const RunResult& result) {
  const Domain& macro = system.macro();
  std::fprintf(log, "%s\n", result.status == RunStatus::normal              ? "normal termination"
                            : result.status == RunStatus::numerical_failure ? ("numerical failure: " + result.message).c_str()
                            : result.status == RunStatus::interrupted       ? ("interrupted: " + result.message).c_str()
                                                                             : ("output failure: " + result.message).c_str());
  for (std::size_t c = 0; c < macro.contacts().size(); ++c)
    std::fprintf(log,
                 "  contact %zu: %lld searches, %zu candidate pairs, %zu in contact at the end, %zu segments with the "
                 "contact thickness reduced to half their shortest edge\n",
                 c + 1, static_cast<long long>(macro.contacts()[c].n_searches()), macro.contacts()[c].n_candidates(),
                 macro.contacts()[c].n_active(), macro.contacts()[c].n_thinned());
  std::vector<const Domain*> domains{&macro};
  for (std::size_t d = 0; d < system.n_meso(); ++d)
    if (system.local(d)) domains.push_back(&system.meso_domain(d));
  for (const Domain* d : domains)
    if (!d->particles().empty())
      std::fprintf(log, "  SPG: %lld kernel updates, %zu bonds broken, %zu particles failed (free mass points), %.1f neighbours on average\n",
                   static_cast<long long>(d->particles().kernel_updates()), d->particles().broken_bonds(), d->particles().n_failed(),
                   d->particles().mean_neighbours());
  if (model.mass_scaling_step != 0.0)
    std::fprintf(log, "  mass scaling (DT2MS %.6g): added mass %.6g, %.3g %% of the physical mass %.6g\n", model.mass_scaling_step,
                 system.added_mass(), 100.0 * system.added_mass() / (system.total_mass() - system.added_mass()),
                 system.total_mass() - system.added_mass());
  // Cost per element-cycle: each domain's elements times its own cycles.
  const Model& macro_model = system.macro_model();
  double element_cycles = static_cast<double>(macro_model.n_shells() + macro_model.n_solids()) * static_cast<double>(std::max<std::int64_t>(result.cycles, 1));
  double meso_here = 0.0, meso_elsewhere = 0.0;  // wall seconds of the meso domains on rank 0 and on the others
  const std::vector<MesoDomainStatistics> statistics = system.statistics();
  for (std::size_t d = 0; d < system.n_meso(); ++d) {
    const Model& m = system.split().meso[d].model;
    const MesoDomainStatistics& s = statistics[d];
    element_cycles += static_cast<double>(m.n_solids()) * static_cast<double>(s.substeps);
    (s.rank == 0 ? meso_here : meso_elsewhere) += s.seconds;
    std::fprintf(log, "  meso domain %lld (rank %d): %lld substeps, %d to %d per macro step, last substep %.6g, wall %.3f s\n",
                 static_cast<long long>(s.id), s.rank, static_cast<long long>(s.substeps), s.smallest_ratio, s.largest_ratio, s.last_step,
                 s.seconds);
    if (model.two_scale.particle_step_floor > 0.0) {
      std::fprintf(log, "    particles' step held at MSFAC %.3g of the first: added mass %.6g, %.3g %% of the domain's mass (budget MSMAX %.3g%s)\n",
                   model.two_scale.particle_step_floor, s.added_mass, 100.0 * s.added_mass / system.meso_mass(d),
                   model.two_scale.particle_mass_budget, s.mass_budget_reached ? ", reached: the step fell below the floor after" : "");
    }
  }
  std::fprintf(log, "  cycles %lld, end time %.6g, wall %.3f s, %.3f us per element-cycle\n", static_cast<long long>(result.cycles),
               result.end_time, result.seconds, 1e6 * result.seconds / element_cycles);
  if (system.n_meso() > 0) {
    const double macro = system.macro_seconds(), coupling = system.coupling_seconds(), exchange = system.exchange_seconds();
    std::fprintf(log, "  wall time: macro domain %.3f s, meso domains %.3f s, coupling %.3f s (%.1f %%), output and the rest %.3f s\n",
                 macro, meso_here, coupling, 100.0 * coupling / result.seconds, result.seconds - macro - meso_here - coupling - exchange);
    if (meso_elsewhere > 0.0)
      std::fprintf(log, "  other ranks: meso domains %.3f s alongside; messages to and from them, waiting included, %.3f s (%.1f %%)\n",
                   meso_elsewhere, exchange, 100.0 * exchange / result.seconds);
  }
  double elements = 0.0, contact = 0.0;
  for (const Domain* d : domains) elements += d->element_seconds(), contact += d->contact_seconds();
  std::fprintf(log, "  per element-cycle: element forces %.3f us, contact %.3f us, the rest %.3f us (%d threads)\n",
               1e6 * elements / element_cycles, 1e6 * contact / element_cycles, 1e6 * (result.seconds - elements - contact) / element_cycles,
               omp_get_max_threads());
}

// The files the run writes into its folder (on every rank), as run_simulation() and
// serve_meso() open them: the manifest's list.
std::vector<std::string> output_files(const Model& model, const TwoScaleSystem& system) {
  std::vector<std::string> names{run_file::messages};
  if (model.output.glstat > 0 && system.n_meso() > 0) names.insert(names.end(), {run_file::domains, run_file::jntforc});
  if (model.output.glstat > 0) names.emplace_back(run_file::glstat);
  if (model.output.nodout > 0 && !model.output.history_nodes.empty()) names.emplace_back(run_file::nodout);
  if (model.output.bndout > 0) names.emplace_back(run_file::bndout);
  if (model.output.d3plot > 0) {
    names.insert(names.end(), {"fields.h5", "fields.xdmf"});
    for (const MesoDomainStatistics& d : system.statistics())
      for (const char* extension : {".h5", ".xdmf"}) names.push_back("fields_meso_" + std::to_string(d.id) + extension);
  }
  return names;
}

// A rank other than 0: its meso domains, window by window as rank 0 orders, and their field
// output (the frames at the deck's interval and the last state). Rank 0 writes everything else.
RunResult serve_meso(const Model& model, const RunOptions& options, TwoScaleSystem& system) {
  RunResult result;
  std::unique_ptr<Fields> fields;
  Schedule fields_at{model.output.d3plot};
  double last = 0.0;
  try {
    if (model.output.d3plot > 0) {
      fields = std::make_unique<Fields>(options.output_folder, system, false);
      fields->write(0.0);
      fields_at.due(0.0);
    }
    system.serve([&](double time) {
      last = time;
      if (fields && fields_at.due(time) && fields->finite()) fields->write(time);
    });
    if (fields && fields->finite() && fields_at.next - model.output.d3plot < last * (1 - 1e-12)) fields->write(last);
  } catch (const std::exception& e) {
    options.exchange->abort(std::string("field output failed: ") + e.what());
  }
  result.end_time = last;
  return result;
}

}  // namespace

RunResult run_simulation(const Model& model, const RunOptions& options, std::ostream& progress) {
  RunResult result;
  std::unique_ptr<TwoScaleSystem> built;
  try {
    built = std::make_unique<TwoScaleSystem>(model, options.exchange);
  } catch (const CouplingSetupError& e) {
    return {RunStatus::input_error, e.what(), 0, 0.0, 0.0};
  }
  TwoScaleSystem& system = *built;
  const std::string& folder = options.output_folder;
  if (options.exchange && options.exchange->active() && options.exchange->rank() != 0) return serve_meso(model, options, system);
  try {
    write_manifest(folder, output_files(model, system));
  } catch (const std::exception& e) {
    return {RunStatus::output_failure, e.what(), 0, 0.0, 0.0};
  }
  File log(std::fopen((std::filesystem::path(folder) / run_file::messages).c_str(), "w"));
  if (!log) return {RunStatus::output_failure, "cannot write " + folder + "/" + run_file::messages, 0, 0.0, 0.0};
  if (!options.program.empty()) std::fprintf(log.get(), "%s\n", options.program.c_str());
  write_summary(log.get(), model, system);
  if (!options.warnings.empty()) {
    std::fprintf(log.get(), "warnings (%zu):\n", options.warnings.size());
    for (const std::string& w : options.warnings) std::fprintf(log.get(), "  %s\n", w.c_str());
    std::fflush(log.get());
  }

  File glstat, nodout, bndout, domains, jntforc;
  if (model.output.glstat > 0 && system.n_meso() > 0) {
    domains = open_csv(folder, run_file::domains, "time,domain,rank,substep,substeps,substeps_last_window,wall_seconds");
    jntforc = open_csv(folder, run_file::jntforc, "time,joint,fx,fy,fz,mx,my,mz,broken_bonds");
  }
  if (model.output.glstat > 0)
    glstat = open_csv(folder, run_file::glstat,
                      "time,dt,kinetic,internal,hourglass,contact,external_work,total,energy_ratio,added_mass,"
                      "momentum_x,momentum_y,momentum_z,angular_momentum_x,angular_momentum_y,angular_momentum_z,broken_bonds");
  if (model.output.nodout > 0 && !model.output.history_nodes.empty()) {
    nodout = open_csv(folder, run_file::nodout, "time,node,x,y,z,dx,dy,dz,vx,vy,vz");
    const auto elsewhere = std::count_if(model.output.history_nodes.begin(), model.output.history_nodes.end(),
                                         [&](int n) { return !system.holds(n); });
    if (elsewhere > 0)
      std::fprintf(log.get(), "  nodout.csv leaves out %lld history nodes of meso domains on other ranks\n", static_cast<long long>(elsewhere));
  }
  if (model.output.bndout > 0) bndout = open_csv(folder, run_file::bndout, "time,kind,set,fx,fy,fz,mx,my,mz");
  Schedule glstat_at{model.output.glstat}, nodout_at{model.output.nodout}, bndout_at{model.output.bndout};
  Schedule fields_at{model.output.d3plot};
  std::unique_ptr<Fields> fields;
  try {
    if (model.output.d3plot > 0) {
      fields = std::make_unique<Fields>(folder, system, true);
      fields->write(0.0);
      fields_at.due(0.0);
    }
  } catch (const std::exception& e) {
    return {RunStatus::output_failure, e.what(), 0, 0.0, 0.0};
  }

  const bool terminal = isatty(STDERR_FILENO);
  const auto start = Clock::now();
  auto last_progress = start;
  double initial_energy = -1.0;
  const double first_dt = system.stable_time_step();
  while (true) {
    const double t = system.time();
    if (model.end_cycle > 0 && system.cycle() >= model.end_cycle) break;
    if (model.end_time > 0 && t >= model.end_time * (1.0 - 1e-12)) break;
    int controlling = -1;
    double dt = system.stable_time_step(&controlling);
    if (!(dt > 1e-6 * first_dt)) {
      result.status = RunStatus::numerical_failure;
      result.message = "time step collapsed to " + std::to_string(dt) + " (initially " + std::to_string(first_dt) + ") at cycle " +
                       std::to_string(system.cycle()) + ", set by " + describe_controlling(system, controlling);
      break;
    }
    if (model.end_time > 0 && t + dt > model.end_time) dt = model.end_time - t;
    if (auto failure = system.step(dt)) {
      result.status = RunStatus::numerical_failure;
      result.message = failure->message;
      break;
    }
    if (fields && fields_at.due(system.time())) {
      try {
        fields->write(system.time());
      } catch (const std::exception& e) {
        result.status = RunStatus::output_failure;
        result.message = e.what();
        fields.reset();  // no more frames; the histories go on being flushed until here
        break;
      }
    }
    const GlobalState g = system.global();
    // An interrupt ends the run here, after this state's histories: they end where the run did.
    const int signal = options.interrupts ? options.interrupts->take() : 0;
    // The histories' time is the state's (t^n, one step behind the fields'): the last step's row
    // would otherwise be left out.
    const bool last = (model.end_time > 0 && system.time() >= model.end_time * (1.0 - 1e-12)) ||
                      (model.end_cycle > 0 && system.cycle() >= model.end_cycle) || signal != 0;
    if (initial_energy < 0.0) initial_energy = g.kinetic + g.internal;
    // An unstable integration shows as energy from nowhere: more than half again what came in. An
    // integration that no longer follows the motion (a step far too large for it, an element
    // turned inside out) shows as energy below zero: internal energy (stored plus dissipated)
    // or what came in negative by more than 1 % of all that flowed in and out.
    const double reference = initial_energy + g.external_work;  // what came in: initial energy plus work
    const double flowed = initial_energy + std::abs(g.external_work);
    const char* broken = reference > 0.0 && g.kinetic + g.internal + g.contact > 1.5 * reference ? "energy balance broken"
                         : g.internal < -0.01 * flowed                                           ? "internal energy below zero"
                         : reference < -0.01 * flowed                                            ? "external work below zero"
                                                                                                  : nullptr;
    if (broken) {
      result.status = RunStatus::numerical_failure;
      result.message = std::string(broken) + " at cycle " + std::to_string(system.cycle()) + ", time " + std::to_string(g.time) +
                       ": kinetic + internal energy " + std::to_string(g.kinetic + g.internal + g.contact) + " (internal " +
                       std::to_string(g.internal) + ") against " + std::to_string(reference) +
                       " put in (unstable: is the time step too large, or the load too fast for the mesh?); the step was set by " +
                       describe_controlling(system, controlling);
      break;
    }
    if (glstat && glstat_at.due(g.time, last)) {
      const double total = g.kinetic + g.internal + g.contact;
      const double ratio = reference != 0.0 ? total / reference : 1.0;
      std::fprintf(glstat.get(), "%.9g,%.6g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%zu\n", g.time,
                   g.dt, g.kinetic, g.internal, g.hourglass, g.contact, g.external_work, total, ratio, system.added_mass(),
                   g.momentum.x(), g.momentum.y(), g.momentum.z(), g.angular_momentum.x(), g.angular_momentum.y(),
                   g.angular_momentum.z(), system.broken_bonds());
      std::fflush(glstat.get());
      if (domains) {  // each meso domain's own step, substeps (in all and in the last window) and cost
        for (const MesoDomainStatistics& d : system.statistics())
          std::fprintf(domains.get(), "%.9g,%lld,%d,%.6g,%lld,%d,%.6g\n", g.time, static_cast<long long>(d.id), d.rank, d.last_step,
                       static_cast<long long>(d.substeps), d.last_ratio, d.seconds);
        std::fflush(domains.get());
        for (const TwoScaleSystem::FastenerLoad& j : system.fastener_loads())  // the force on each joint's fastener
          std::fprintf(jntforc.get(), "%.9g,%lld,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%zu\n", g.time, static_cast<long long>(j.id), j.force.x(),
                       j.force.y(), j.force.z(), j.moment.x(), j.moment.y(), j.moment.z(), j.broken_bonds);
        std::fflush(jntforc.get());
      }
    }
    if (bndout && bndout_at.due(g.time, last)) {
      for (const Reaction& r : system.reactions())
        std::fprintf(bndout.get(), "%.9g,%s,%lld,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", g.time, r.kind.c_str(),
                     static_cast<long long>(r.set), r.force.x(), r.force.y(), r.force.z(), r.moment.x(), r.moment.y(),
                     r.moment.z());
      std::fflush(bndout.get());
    }
    if (nodout && nodout_at.due(system.time(), last)) {
      for (int n : model.output.history_nodes) {
        if (!system.holds(n)) continue;  // in a meso domain on another rank (messages.log says so)
        const auto i = static_cast<std::size_t>(n);
        const Vec3& x = system.position(n);
        const Vec3 d = x - model.position[i];
        const Vec3& v = system.velocity(n);
        std::fprintf(nodout.get(), "%.9g,%lld,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", system.time(),
                     static_cast<long long>(model.node_id[i]), x.x(), x.y(), x.z(), d.x(), d.y(), d.z(), v.x(), v.y(), v.z());
      }
      std::fflush(nodout.get());
    }
    if (signal != 0) {
      result.status = RunStatus::interrupted, result.signal = signal;
      result.message = std::string(signal == SIGINT ? "SIGINT" : "SIGTERM") + " at cycle " + std::to_string(system.cycle()) +
                       ", time " + std::to_string(system.time()) + ": the results hold the run up to here";
      break;
    }
    const auto now = Clock::now();
    if (!options.quiet && now - last_progress > std::chrono::milliseconds(terminal ? 250 : 5000)) {
      last_progress = now;
      const double elapsed = std::chrono::duration<double>(now - start).count();
      const double done = model.end_time > 0 ? system.time() / model.end_time
                                             : static_cast<double>(system.cycle()) / static_cast<double>(model.end_cycle);
      char line[160];
      std::snprintf(line, sizeof line, "cycle %lld  t %.4g  dt %.3g  %5.1f%%  elapsed %s  ETA %s",
                    static_cast<long long>(system.cycle()), system.time(), dt, 100.0 * done, duration(elapsed).c_str(),
                    done > 0 ? duration(elapsed * (1.0 - done) / done).c_str() : "?");
      progress << (terminal ? "\r" : "") << line << (terminal ? "" : "\n") << std::flush;
    }
  }
  // The last state is always in the field output: the end of the run, or what it was when it
  // failed, unless a value stopped being finite (results never hold NaN; the log says why).
  if (fields && !system.all_finite()) {
    std::fprintf(log.get(), "  no final field frame: the state holds values that are not finite\n");
  } else if (fields && (result.status != RunStatus::normal || fields_at.next - model.output.d3plot < system.time() * (1 - 1e-12))) {
    try {
      fields->write(system.time());
    } catch (const std::exception& e) {
      result.status = RunStatus::output_failure;
      result.message = e.what();
    }
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  result.cycles = system.cycle();
  result.end_time = system.time();
  if (!options.quiet && terminal) progress << "\n";
  system.stop();  // the other ranks' last frames are theirs to write
  write_end_log(log.get(), model, system, result);
  return result;
}

}  // namespace solver
