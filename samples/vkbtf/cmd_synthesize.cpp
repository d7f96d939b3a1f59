// `vkbtf synthesize FILE.exr --out TILES.exr`: the Wang-tile set of a compressed BTF, its report
// (table on stdout, JSON with --report) and the pictures beside the output.
#include <cstdio>

#include "commands.hpp"
#include "core/atomic_output.hpp"
#include "synth/synthesize.hpp"

namespace vkbtf::cli {

int run_synthesize(const SynthesizeOptions& o) {
  {
    // Unwritable outputs fail before the work (and a report that cannot be written must not
    // come after a committed tile set). The probes are gone before the writers start.
    AtomicOutput probe_out(o.out);
    if (!o.report.empty()) {
      AtomicOutput probe_report(o.report);
    }
  }
  synth::SynthesizeOptions s = o.settings;
  s.view_weights = synth::view_weighting_from_string(o.view_weights);
  s.backend = gpu::compute_backend_from_string(o.backend);
  const synth::SynthesisReport report = synth::synthesize_tile_set(o.input, o.out, s);
  std::fputs(report.to_table().c_str(), stdout);
  if (!report.warning.empty()) std::fprintf(stderr, "vkbtf synthesize: warning: %s\n", report.warning.c_str());
  for (const std::string& note : report.quality.notes)
    std::fprintf(stderr, "vkbtf synthesize: note: %s\n", note.c_str());
  if (!o.report.empty()) {
    const std::string json = report.to_json();
    write_file_atomically(o.report, json.data(), json.size());
  }
  return 0;
}

}  // namespace vkbtf::cli
