#include "fracopt/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

#include "fracopt/io/atomic_file.hpp"
#include "fracopt/report/surrogate_report.hpp"

#include "charts.hpp"
#include "sections.hpp"

namespace fracopt::report {

namespace fs = std::filesystem;

Document build_report(const ReportInput& in, const ReportOptions& options,
                      std::vector<Figure>* figures, std::vector<std::string>* warnings) {
  const Gnuplot gnuplot(options.gnuplot);
  // Draws a chart into a Figure; a failure becomes a warning and a note in the text.
  const auto draw = [&](const std::optional<ChartSpec>& spec, const std::string& title,
                        const std::string& caption, std::vector<Block>& blocks) {
    if (!spec) return;
    const ChartImage img = gnuplot.draw(*spec);
    if (img.error) {
      warnings->push_back("chart '" + spec->name + "' not drawn: " + *img.error);
      blocks.push_back(Paragraph{"Chart \"" + title + "\" not drawn: " + *img.error, true});
      return;
    }
    Figure f{title, img.file, img.mime, img.content, caption};
    figures->push_back(f);
    blocks.push_back(f);
  };

  Document doc;
  const std::string name = sections::design_string(in.design_raw, "name");
  doc.title = (in.optimize ? "Stage design report: " : "Simulation report: ") + name;
  doc.subtitle = sections::design_string(in.design_raw, "description");

  doc.sections.push_back(sections::overview(in));
  bool stage_from_file = false;
  const nlohmann::json stage = stage_design_of(in, &stage_from_file);
  if (in.optimize) {
    doc.sections.push_back(sections::stage_and_well(in));
    doc.sections.push_back(sections::optimum(in));
    doc.sections.push_back(sections::search(in));
    Section hist{"Optimization history", {}};
    if (in.extra.evaluations) {
      const auto& rows = *in.extra.evaluations;
      const std::string maximised = sections::objective_label(in);
      draw(charts::history(rows, maximised), sections::capitalised(maximised) + " per evaluation",
           "Each evaluation in the order it finished, with the best value found so far. "
           "Failed evaluations are drawn at 0; the optimizer saw the documented penalty.",
           hist.blocks);
      draw(charts::variables(rows, in.extra.optimum.value_or(nlohmann::json::object()), maximised),
           sections::capitalised(maximised) + " against each variable",
           "Blue: evaluations whose other variables lie within 25 % of their explored range "
           "of the optimum; grey: the rest; red star: the confirmed optimum.",
           hist.blocks);
      hist.blocks.push_back(sections::fidelity_use_table(rows));
      if (auto t = sections::screen_vs_confirm_table(rows)) {
        hist.blocks.push_back(*t);
        const bool one_level = std::adjacent_find(rows.fidelity.begin(), rows.fidelity.end(),
                                                  std::not_equal_to<>()) == rows.fidelity.end();
        hist.blocks.push_back(Paragraph{
            one_level
                ? "The ladder has one level: the confirmation re-runs the point at the same "
                  "fidelity with other seeds, so the difference is seed-to-seed scatter, not a "
                  "preset's error; the speed-vs-accuracy of the presets is in the project's "
                  "reports/fidelity/."
                : "The difference is what the cheaper preset costs in accuracy at the points "
                  "this run confirmed; the knob-by-knob calibration against the reference preset "
                  "is in the project's reports/fidelity/."});
      }
    } else {
      hist.blocks.push_back(Paragraph{"The file holds no /evaluations table.", true});
    }
    doc.sections.push_back(std::move(hist));
    // The surrogate refitted to the evaluations: partial dependence and bound warnings.
    Section sur{"Surrogate: partial dependence and bounds", {}};
    const RunAnalysis analysis = analyse_run(in);
    sur.blocks = sections::surrogate_text(in, analysis);
    const std::string objective = sections::objective_label(in);
    for (std::size_t v = 0; v < analysis.partial_dependence.size(); ++v) {
      const auto label = charts::variable_label(analysis.variables[v].name);
      draw(charts::partial_dependence(analysis, v, objective),
           "Partial dependence on " + (label ? *label : analysis.variables[v].name),
           sections::partial_dependence_caption(analysis, v), sur.blocks);
    }
    doc.sections.push_back(std::move(sur));
  }
  // An optimize report leads with the field design; a simulate report with its simulation.
  const auto field_sections = [&] {
    doc.sections.push_back(sections::stage_design(in, stage, stage_from_file));
    if (sections::stage_available(stage)) doc.sections.push_back(sections::pump_schedule(stage));
  };
  if (in.optimize) field_sections();

  if (in.summary) {
    Section sim = sections::simulation(in);
    draw(charts::bank_profile(*in.summary, in.design), "Sandbank profile H(x)",
         "Height of the highest settled particle in each fluid-grid column at the end of the "
         "run; dashed lines: bank edges g_L and g_R of eq. (16).",
         sim.blocks);
    if (in.last_snapshot) {
      char t[64];
      std::snprintf(t, sizeof t, "%.3g", in.last_snapshot->time_s);
      draw(charts::sandbank(*in.last_snapshot, in.design), "Sandbank from the particle snapshot",
           "Every particle of the last snapshot (model time " + std::string(t) +
               " s), seen through the slot face; colour: adhesive cluster, grey: in no cluster.",
           sim.blocks);
    }
    if (in.series) {
      draw(charts::pore_ratio_and_height(*in.series), "Pore volume ratio and bank height",
           "C(t) of eqs. (15)-(16) and the highest bank column, model time.", sim.blocks);
      draw(charts::particle_counts(*in.series), "Particle counts", "", sim.blocks);
    }
    doc.sections.push_back(std::move(sim));
  }
  if (!in.optimize) field_sections();
  doc.sections.push_back(sections::design_inputs(in));
  doc.sections.push_back(sections::fidelity(in));
  doc.sections.push_back(sections::assumptions(in, stage));
  doc.sections.push_back(sections::limitations(in));
  return doc;
}

ReportOutput write_report(const fs::path& results_path, const fs::path& out_dir,
                          const ReportOptions& options) {
  const ReportInput in = read_report_input(results_path);  // nothing written before this passes
  ReportOutput out;
  std::vector<Figure> figures;
  const Document doc = build_report(in, options, &figures, &out.warnings);
  fs::create_directories(out_dir / "charts");
  for (const auto& f : figures) {
    io::write_text_atomically(out_dir / f.file, f.content);
    out.charts.push_back(out_dir / f.file);
  }
  out.markdown = out_dir / "report.md";
  out.html = out_dir / "report.html";
  io::write_text_atomically(out.markdown, render_markdown(doc));
  io::write_text_atomically(out.html, render_html(doc));
  return out;
}

}  // namespace fracopt::report
