#include <intact/gmsh/read_gmsh_surface.h>

#include <gmsh.h>

#include <cmath>
#include <fstream>
#include <map>
#include <mutex>

namespace intact
{
  namespace
  {
    std::mutex gmsh_lock;

    /// Gmsh initialised for one read, finalised on every way out.
    struct GmshSession
    {
      GmshSession()
      {
        gmsh::initialize();
        gmsh::option::setNumber("General.Terminal", 0);
        gmsh::option::setNumber("General.Verbosity", 0);
      }
      ~GmshSession()
      {
        gmsh::finalize();
      }
    };

    /// The (dim 2) entities to read, each with the tag its triangles get.
    std::vector<std::pair<int, int>>
    tagged_surfaces()
    {
      std::vector<std::pair<int, int>> surfaces;
      gmsh::vectorpair groups;
      gmsh::model::getPhysicalGroups(groups, 2);
      for (const auto &[dim, physical] : groups)
        {
          std::vector<int> entities;
          gmsh::model::getEntitiesForPhysicalGroup(dim, physical, entities);
          for (const int e : entities)
            surfaces.push_back({e, physical});
        }
      if (surfaces.empty())
        {
          gmsh::vectorpair entities;
          gmsh::model::getEntities(entities, 2);
          for (const auto &[dim, e] : entities)
            surfaces.push_back({e, e});
        }
      return surfaces;
    }
  } // namespace

  SurfaceMesh
  read_gmsh_surface(const std::string &path)
  {
    if (!std::ifstream(path))
      throw InputError(path, 0, "cannot open the file");
    const std::lock_guard<std::mutex> lock(gmsh_lock);
    GmshSession session;
    try
      {
        gmsh::open(path);
      }
    catch (...)
      {
        throw InputError(path, 0, "Gmsh cannot read it as a mesh");
      }
    SurfaceMesh s;
    std::map<std::size_t, VertexId> index;
    std::vector<std::size_t> node_tags;
    std::vector<double> coords, parametric;
    gmsh::model::mesh::getNodes(node_tags, coords, parametric, -1, -1, true, false);
    std::map<std::size_t, Point3> node;
    for (std::size_t i = 0; i < node_tags.size(); ++i)
      node[node_tags[i]] = {coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]};
    for (const auto &[entity, tag] : tagged_surfaces())
      {
        std::vector<int> types;
        std::vector<std::vector<std::size_t>> elements, nodes;
        gmsh::model::mesh::getElements(types, elements, nodes, 2, entity);
        for (std::size_t k = 0; k < types.size(); ++k)
          {
            if (types[k] != 2)
              throw InputError(path, 0,
                               "surface " + std::to_string(entity) + " has elements of Gmsh type " +
                                 std::to_string(types[k]) + " (element " + std::to_string(elements[k].front()) +
                                 "): intact needs triangles (type 2)");
            for (std::size_t j = 0; j + 2 < nodes[k].size(); j += 3)
              {
                std::array<VertexId, 3> t;
                for (int c = 0; c < 3; ++c)
                  {
                    const std::size_t n = nodes[k][j + c];
                    const auto it = node.find(n);
                    if (it == node.end())
                      throw InputError(path, 0, "triangle " + std::to_string(elements[k][j / 3]) +
                                                  " names node " + std::to_string(n) + ", which the file lacks");
                    const auto [at, fresh] = index.emplace(n, static_cast<VertexId>(s.points.size()));
                    if (fresh)
                      s.points.push_back(it->second);
                    t[c] = at->second;
                  }
                s.triangles.push_back(t);
                s.tags.push_back(tag);
              }
          }
      }
    if (s.triangles.empty())
      throw InputError(path, 0, "the file has no surface triangles");
    for (std::size_t v = 0; v < s.points.size(); ++v)
      if (!std::isfinite(s.points[v][0]) || !std::isfinite(s.points[v][1]) || !std::isfinite(s.points[v][2]))
        throw InputError(path, 0, "vertex " + std::to_string(v) + " has a non-finite coordinate");
    return s;
  }
} // namespace intact

extern "C" bool
intact_gmsh_read_surface(const std::string &path, intact::SurfaceMesh &surface, std::size_t &line,
                         std::string &problem)
{
  try
    {
      surface = intact::read_gmsh_surface(path);
      return true;
    }
  catch (const intact::InputError &e)
    {
      line    = e.line;
      problem = e.problem;
    }
  catch (const std::exception &e)
    {
      line    = 0;
      problem = e.what();
    }
  return false;
}
