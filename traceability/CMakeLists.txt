# The traceability matrix (etalon trace, etalon report): each numbered equation to the code citing
# it, its errata rows, its generated kernel, its runtime entry and its tests, read from the source
# tree as text. On the symbolic library (the catalogue, the errata table, the kernels' operation
# counts); a stage of its own, outside the directories it scans, so that it never cites itself. An
# OBJECT library as symbolic's: the command links both.
add_library(etalon_traceability OBJECT traceability.cpp)
etalon_stage_include_root(etalon_traceability traceability)
target_link_libraries(etalon_traceability PUBLIC etalon_symbolic nlohmann_json::nlohmann_json)
