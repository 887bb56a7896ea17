#include <intact/geometry/quality.h>
#include <intact/io/write_vtu.h>

namespace intact
{
  void
  write_vtu(std::ostream &out, const VolumeMesh &volume)
  {
    out.precision(17);
    const auto &p = volume.points;
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << p.size() << "\" NumberOfCells=\"" << volume.tets.size()
        << "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const Point3 &x : p)
      out << x[0] << ' ' << x[1] << ' ' << x[2] << '\n';
    out << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (const auto &t : volume.tets)
      out << t[0] << ' ' << t[1] << ' ' << t[2] << ' ' << t[3] << '\n';
    out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t i = 1; i <= volume.tets.size(); ++i)
      out << 4 * i << '\n';
    out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < volume.tets.size(); ++i)
      out << "10\n"; // VTK_TETRA
    out << "</DataArray>\n</Cells>\n<CellData Scalars=\"region\">\n"
        << "<DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < volume.tets.size(); ++i)
      out << (i < volume.regions.size() ? volume.regions[i] : 0) << '\n';
    out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"gamma\" format=\"ascii\">\n";
    for (const auto &t : volume.tets)
      out << gamma_quality(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) << '\n';
    out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"min_dihedral\" format=\"ascii\">\n";
    for (const auto &t : volume.tets)
      out << min_dihedral_angle(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) << '\n';
    out << "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  }
} // namespace intact
