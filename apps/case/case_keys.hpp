#pragma once
// Internal to the case reader: the declared tables of a case file, one per TOML table. Each
// is defined, with its keys and its section of cases/KEYS.md, in one of flow_keys.cpp,
// mesh_keys.cpp, boundary_keys.cpp, body_keys.cpp and coupling_keys.cpp.

#include "apps/case/key.hpp"

namespace valvefsi::cases::detail {

extern const Table<CaseConfig> kCaseTable;  // [case]: the name, stored in CaseConfig itself
extern const Table<MeshConfig> kMeshTable;
extern const Table<ChannelCylinderParams> kChannelCylinderTable;
extern const Table<ValveChannelParams> kValveChannelTable;
extern const Table<BlockChannelParams> kBlockChannelTable;
extern const Table<BileafletChannelParams> kBileafletChannelTable;
extern const Table<GeometryParams> kGeometryTable;
extern const Table<ChannelCylinder3dParams> kChannelCylinder3dTable;
extern const Table<BodyConfig> kBodyTable;
extern const Table<BeamConfig> kBeamTable;
extern const Table<ContactConfig> kContactTable;
extern const Table<MeshMotionConfig> kMeshMotionTable;
extern const Table<CouplingConfig> kCouplingTable;
extern const Table<FluidConfig> kFluidTable;
extern const Table<IndicesConfig> kIndicesTable;
extern const Table<BoundaryConfig> kBoundaryTable;
extern const Table<ClosedPhaseConfig> kClosedPhaseTable;
extern const Table<TimeConfig> kTimeTable;
extern const Table<NewtonConfig> kNewtonTable;
extern const Table<LinearSolverConfig> kLinearSolverTable;
extern const Table<ForcesConfig> kForcesTable;
extern const Table<OutputConfig> kOutputTable;

}  // namespace valvefsi::cases::detail
