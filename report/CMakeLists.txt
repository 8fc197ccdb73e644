# The report (`etalon report DIR`): one HTML page of the proofs, the laws one by one, the errata, the
# traceability matrix, the cross-check on Simbody, the example scenarios, the Monte Carlo campaigns
# and the loop as flight has it, its plots drawn by gnuplot (found on PATH at run time), its
# formulas typeset by KaTeX (libjs-katex). On top of verify/, traceability/ and the campaigns; the
# command (app/verbs/report_command.cpp) parses, prints and publishes the directory.
add_library(etalon_report
  report.cpp              # the inputs loaded and checked, then the page section by section
  report_directory.cpp    # what DIR may hold: nothing but an earlier report (its manifest)
  gnuplot.cpp page_text.cpp math_render.cpp
  campaign_comparison.cpp baseline_examples.cpp trajectory_plot.cpp
  # One file per section of the page (report_sections.hpp), in the page's order.
  section_proofs.cpp section_laws.cpp section_errata.cpp section_traceability.cpp section_crosscheck.cpp
  section_examples.cpp section_campaigns.cpp section_sweeps.cpp section_sweeps_page.cpp
)
etalon_stage_include_root(etalon_report report)
target_link_libraries(etalon_report PUBLIC etalon_verify etalon_traceability etalon_symbolic etalon_campaign
                                           nlohmann_json::nlohmann_json)
