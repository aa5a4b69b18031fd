// The seed's own files, read and written at the edge in the seed's units:
// the .FLY flight deck exactly as DATAFORM writes it (a title, 28 values one
// per line, 30 sounding levels in geopotential km and kelvin, then XINN time
// and altitude points), .GAF gas and film constants, .CMV heat-transfer and
// added-mass coefficients and .RFV drag models.
#pragma once

#include <iosfwd>
#include <string>

#include "ascent/scenario.hpp"

namespace ascent {

// Parses a .FLY deck into a scenario with the seed_1985 model (FROUDE's DATA
// defaults). name labels the errors ("case.fly:12: ...").
Scenario read_fly(std::istream& in, const std::string& name);
Scenario read_fly_file(const std::string& path);
void write_fly(std::ostream& out, const Scenario& scenario);

// .GAF: title + ALF, BET, GAM, CV, CF, WOW, AYV, RYV, TYV, AYR, EYR, RYR, TYR, AYRG.
// A null value keeps FROUDE's DATA value, and `notes` (when given) says so at its line.
void read_gaf(std::istream& in, const std::string& name, ModelSpec& model, std::vector<std::string>* notes = nullptr);
void write_gaf(std::ostream& out, const ModelSpec& model);
// .CMV: title + CQ1..CQ11, GN1, GN2, GN3, CM, VL (nulls as for the .GAF).
void read_cmv(std::istream& in, const std::string& name, ModelSpec& model, std::vector<std::string>* notes = nullptr);
void write_cmv(std::ostream& out, const ModelSpec& model);
// .RFV: title, JSEG (1..20), then per term the coefficient and the Re, Fr, VB exponents.
DragModel read_rfv(std::istream& in, const std::string& name);
void write_rfv(std::ostream& out, const DragModel& drag);

// Applies the optional files of the CLI (--gaf, --cmv, --rfv) to a scenario;
// the .GAF's and .CMV's null values are noted in its import_notes.
void apply_gaf_file(Scenario& scenario, const std::string& path);
void apply_cmv_file(Scenario& scenario, const std::string& path);
void apply_rfv_file(Scenario& scenario, const std::string& path);

}  // namespace ascent
