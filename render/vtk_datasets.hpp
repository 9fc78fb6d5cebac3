#pragma once
// FrameData <-> VTK data sets, the in-memory half of the VTK files
// (render/vtk_files.hpp writes and reads them). Physics arrays are Float64,
// counts and ids UInt32, so that a file read back gives the same bits.
//
// particles (vtkPolyData): points = centres (m), one VTK_VERTEX per point
//   (ParaView and vtkOpenGLSphereMapper draw vertices), point data
//   "id" UInt32, "radius" (m), "velocity" (m/s, 3), "speed" (m/s),
//   "angular_velocity" (rad/s, 3), "stress" (Pa, 6: xx yy zz xy yz zx, the
//   order of ParaView's symmetric tensors), "contacts" UInt32,
//   "initial_layer" UInt32.
// walls (vtkUnstructuredGrid): points (m), VTK_QUAD cells, VTK_TRIANGLE
//   where cells[k][3] == kNoCorner; point data "displacement" (m, 3), cell
//   data "von_mises" (Pa).
// solids (vtkUnstructuredGrid): points (m), VTK_TETRA cells; point data
//   "displacement" (m, 3: x - X), "velocity" (m/s, 3); cell data
//   "stress" (Pa, 6: the Cauchy stress, xx yy zz xy yz zx, ParaView's
//   symmetric tensor), "principal_stress" (Pa, 3: s1 >= s2 >= s3),
//   "von_mises" (Pa).
// contacts (vtkPolyData): points = all particle centres (m), so that a line's
//   two point ids are the pair's ParticleFrame indices; one VTK_LINE per
//   contact, cell data "normal_force" (N).
// stamp_time adds field data "TimeValue" (s, which ParaView shows) and "step"
// (UInt64); write_vtk_snapshot (vtk_files.hpp) stamps every file it writes.
//
// The *_to_vtk functions throw std::invalid_argument when the frame is
// inconsistent (arrays of different lengths, an index out of range): a
// file must never be written that cannot be read back. The *_from_vtk
// functions throw std::runtime_error naming `source` (the file) and the
// missing or wrong array when the data set is not one gfem wrote.
#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>

#include "render/frame_data.hpp"

class vtkDataObject;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace gfem::render {

vtkSmartPointer<vtkPolyData> particles_to_vtk(const ParticleFrame& particles);
vtkSmartPointer<vtkUnstructuredGrid> walls_to_vtk(const WallFrame& walls);
vtkSmartPointer<vtkUnstructuredGrid> solids_to_vtk(const SolidFrame& solids);
vtkSmartPointer<vtkPolyData> contacts_to_vtk(const ParticleFrame& particles, const ContactNetwork& contacts);

void stamp_time(vtkDataObject& data, std::uint64_t step, double time_s);
// The planes of the instant as field data ("plane_point", "plane_normal",
// one tuple per plane) of the particles' data set, so that gfem render draws
// them as the run did; none written without planes.
void stamp_planes(vtkDataObject& data, const PlaneFrame& planes);
PlaneFrame planes_from_vtk(vtkDataObject* data, const std::string& source = "particle data set");

ParticleFrame particles_from_vtk(vtkPolyData* data, const std::string& source = "particle data set");
WallFrame walls_from_vtk(vtkUnstructuredGrid* data, const std::string& source = "wall data set");
SolidFrame solids_from_vtk(vtkUnstructuredGrid* data, const std::string& source = "solid data set");
ContactNetwork contacts_from_vtk(vtkPolyData* data, const std::string& source = "contact data set");

}  // namespace gfem::render
