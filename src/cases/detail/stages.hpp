// Private: the pipeline's stages, each in its own file so that each stage's
// library (dynamics, losses, thermal) stays out of the others' translation units.
#pragma once

#include <memory>
#include <string>

#include "vbelt/cases/pipeline.hpp"
#include "vbelt/cases/static_state.hpp"

namespace vbelt::cases::detail {

/// Capstan check of the torque-balance span tensions on every pulley (see
/// stage_capacity.cpp); throws InvalidInput naming the case, the pulley, the
/// needed and the available tension ratio if the loads exceed the friction
/// capacity.
void check_capacity(const Case& c, const StaticState& st);
/// Power losses from the dynamics, the quasi-static theory or the case's
/// given values (`progress` forwarded to the dynamics); `report` receives the dynamics' run summary and `state` (if
/// given) the belt at its end (if run).
losses::PowerLosses compute_losses(const Case& c, const StaticState& st, const PipelineOptions& o,
                                   std::string& report, dynamics::BeltState* state = nullptr,
                                   const ProgressCallback& progress = {});
/// The belt's cross-section mesh (settings element_size, element_order).
std::shared_ptr<const thermal::Mesh> section_mesh(const Case& c, const PipelineOptions& o);
/// Equivalent thermal loads of the losses on the section `mesh`.
LoadResult compute_loads(const Case& c, const StaticState& st, const PipelineOptions& o,
                         const losses::PowerLosses& power, const thermal::Mesh& mesh);
/// Transient + steady FEM on `mesh` under `loads`, with or without pulley
/// coupling (fills the thermal fields of r; reads nothing back from r).
void compute_temperature(const Case& c, const StaticState& st, const PipelineOptions& o,
                         const losses::PowerLosses& power, const LoadResult& loads, const thermal::Mesh& mesh,
                         CaseResult& r, const ProgressCallback& progress = {});
/// The case's fields in `case_dir` (each atomically): field.vtu (final),
/// field_steady.vtu, field_NNNN.vtu per snapshot and field.pvd listing them.
void write_field(const std::string& case_dir, const CaseResult& r);

}  // namespace vbelt::cases::detail
