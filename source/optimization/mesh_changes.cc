#include <intact/optimization/mesh_changes.h>

#include <algorithm>

namespace intact
{
  namespace
  {
    constexpr std::array<VertexId, 4> free_slot{invalid_vertex, invalid_vertex, invalid_vertex, invalid_vertex};

    /// The vertices of slot @p t, or free_slot.
    std::array<VertexId, 4>
    slot_vertices(const TetMesh &mesh, const TetId t)
    {
      if (t >= mesh.n_tet_slots() || mesh.is_deleted(t))
        return free_slot;
      const VertexId *v = mesh.vertices(t);
      return {v[0], v[1], v[2], v[3]};
    }

    void
    mark(const std::array<VertexId, 4> &v, std::vector<char> &touched)
    {
      for (const VertexId x : v)
        if (x < touched.size()) // neither invalid nor the infinite vertex
          touched[x] = 1;
    }
  } // namespace

  void
  MeshChanges::snapshot(const TetMesh &mesh)
  {
    tets_.resize(mesh.n_tet_slots());
    for (TetId t = 0; t < tets_.size(); ++t)
      tets_[t] = slot_vertices(mesh, t);
    points_ = mesh.points();
  }

  void
  MeshChanges::mark_touched(const TetMesh &mesh, std::vector<char> &touched, std::vector<TetId> *changed_slots) const
  {
    touched.resize(std::max(touched.size(), mesh.n_vertices()), 0);
    std::vector<char> moved(mesh.n_vertices(), 0);
    for (VertexId v = 0; v < mesh.n_vertices(); ++v)
      moved[v] = v >= points_.size() || mesh.point(v) != points_[v];
    for (TetId t = 0; t < std::max<std::size_t>(tets_.size(), mesh.n_tet_slots()); ++t)
      {
        const auto now = slot_vertices(mesh, t);
        const auto before = t < tets_.size() ? tets_[t] : free_slot;
        if (now != before)
          {
            mark(now, touched);
            mark(before, touched);
            if (changed_slots)
              changed_slots->push_back(t);
            continue;
          }
        for (const VertexId x : now)
          if (x < moved.size() && moved[x])
            {
              mark(now, touched);
              if (changed_slots)
                changed_slots->push_back(t);
              break;
            }
      }
  }
} // namespace intact
