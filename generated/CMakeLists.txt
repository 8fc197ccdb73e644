# Committed output of `etalon generate`; never edit by hand.
add_library(etalon_generated INTERFACE)
etalon_stage_include_root(etalon_generated generated)  # standard headers and generated/ only
