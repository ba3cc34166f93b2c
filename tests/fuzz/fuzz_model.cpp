// fuzz_model: libFuzzer target for what `twoscale run` does with a deck before the first cycle.
//
// Reads the input as deck text (named "/nonexistent/fuzz.k", includes not followed, so nothing
// outside the input is ever opened). When it reads without errors, builds the model from it; when
// that has no errors either and the model is small, sets up the two-scale system (domains split,
// couplings projected) and takes its first stable time step, as run_simulation does. A coupling
// that cannot be set up is an input error (CouplingSetupError), not a finding. Crashes, leaks and
// undefined behaviour are found by the sanitizers the target is built with (see CMakeLists.txt).
//
//   build-fuzz/bin/fuzz_model -max_total_time=60 -dict=tests/fuzz/keyword.dict CORPUS_COPY_DIR

#include <omp.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "keyword/deck.hpp"
#include "keyword/diagnostics.hpp"
#include "keyword/reader.hpp"
#include "solver/model_builder.hpp"
#include "solver/shell_coupling.hpp"
#include "solver/two_scale_system.hpp"

namespace {

const std::string kName = "/nonexistent/fuzz.k";

// Beyond this many nodes or elements the system's set-up alone takes long enough to slow the
// search down without reaching code a smaller deck does not.
constexpr std::size_t kLargestSystem = 2000;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  omp_set_num_threads(1);  // one input at a time on one core: threads only add noise to coverage
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const keyword::ReadOptions options{.keep_mesh_text = false, .follow_includes = false};

  keyword::Diagnostics read_diagnostics;
  const keyword::Deck deck = keyword::read_deck_text(input, kName, read_diagnostics, options);
  if (read_diagnostics.has_errors()) return 0;  // build_model's precondition

  keyword::Diagnostics model_diagnostics;
  const solver::Model model = solver::build_model(deck, model_diagnostics);
  if (model_diagnostics.has_errors()) return 0;  // such a model must not be run

  if (model.position.size() > kLargestSystem || model.shell_nodes.size() + model.solid_nodes.size() > kLargestSystem)
    return 0;
  try {
    solver::TwoScaleSystem system(model);
    (void)system.stable_time_step();
  } catch (const solver::CouplingSetupError&) {
    // an input error found when the couplings are set up: run_simulation reports it
  }
  return 0;
}
