// Fixture for generated_standalone_detects: uses std::vector without including it (refused).
#pragma once
inline double law_not_self_contained(const std::vector<double>& v) { return v.at(0); }
