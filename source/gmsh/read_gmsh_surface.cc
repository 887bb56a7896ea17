#include <intact/gmsh/read_gmsh_surface.h>

#include <intact/geometry/bounding_box.h>
#include <intact/geometry/predicates.h>
#include <intact/mesh/ray_parity.h>

#include <gmsh.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <algorithm>
#include <map>
#include <mutex>
#include <set>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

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
        // No script may be run, nor the user's option files read.
        gmsh::initialize(0, nullptr, false);
        gmsh::option::setNumber("General.Terminal", 0);
        gmsh::option::setNumber("General.Verbosity", 0);
      }
      ~GmshSession()
      {
        gmsh::finalize();
      }
    };

    /**
     * Refuses anything but a mesh file before the SDK sees it: gmsh::open()
     * reads a file it does not recognise as a mesh as a Gmsh script, whose
     * SystemCall runs shell commands and whose Printf writes files.  A
     * mesh file's first line is $MeshFormat (MSH 2 and 4, ASCII or binary)
     * or $NOD (MSH 1).  Reads from @p fd, the descriptor the SDK then reads
     * through, so the file checked is the file read.
     */
    void
    require_mesh_header(const std::string &path, const int fd)
    {
      char start[16] = {};
      const ssize_t n = ::pread(fd, start, sizeof start - 1, 0);
      if (n < 0)
        throw FileAccessError(path, std::string("cannot read the file: ") + std::strerror(errno));
      std::string line(start, static_cast<std::size_t>(n));
      line = line.substr(0, line.find_first_of("\r\n"));
      if (line != "$MeshFormat" && line != "$NOD")
        throw InputError(path, 1,
                         "not a Gmsh mesh file: its first line must be $MeshFormat (MSH 2 and 4) or $NOD (MSH 1); "
                         "intact never reads a .msh file as a Gmsh script");
    }

    /// The names of the physical groups of dimension @p dimension, by number.
    std::map<int, std::string>
    physical_names(const int dimension)
    {
      std::map<int, std::string> names;
      gmsh::vectorpair groups;
      gmsh::model::getPhysicalGroups(groups, dimension);
      for (const auto &[dim, tag] : groups)
        {
          std::string name;
          gmsh::model::getPhysicalName(dim, tag, name);
          if (!name.empty())
            names[tag] = name;
        }
      return names;
    }

    /**
     * Every surface entity, each with the tag its triangles get: the
     * smallest physical surface it belongs to, or 0 (the untagged default)
     * when it belongs to none.  A file without any physical surface tags
     * each entity's triangles by the entity's own number.
     */
    std::vector<std::pair<int, int>>
    tagged_surfaces()
    {
      gmsh::vectorpair groups;
      gmsh::model::getPhysicalGroups(groups, 2);
      gmsh::vectorpair entities;
      gmsh::model::getEntities(entities, 2);
      std::vector<std::pair<int, int>> surfaces;
      for (const auto &[dim, e] : entities)
        {
          if (groups.empty())
            {
              surfaces.push_back({e, e});
              continue;
            }
          std::vector<int> physical;
          gmsh::model::getPhysicalGroupsForEntity(dim, e, physical);
          surfaces.push_back({e, physical.empty() ? 0 : *std::min_element(physical.begin(), physical.end())});
        }
      return surfaces;
    }

    /**
     * The side of triangle @p k on which the closed surface made of
     * @p shell (triangle indices, @p k among them) encloses its volume:
     * +1 for the side its normal (b - a) x (c - a) points to, -1 for the
     * other, by the parity of the crossings of a ray from the triangle's
     * centroid along the normal with the other triangles, decided by exact
     * orientation tests.  0 where the ray grazes an edge or a vertex (the
     * caller tries another triangle).
     */
    int
    inner_side(const SurfaceMesh &s, const std::vector<std::size_t> &shell, const std::size_t k, const double reach)
    {
      const auto &t = s.triangles[k];
      const Point3 &a = s.points[t[0]], &b = s.points[t[1]], &c = s.points[t[2]];
      const Point3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      Point3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
      const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (!(length > 0))
        return 0;
      const Point3 from{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
      const Point3 to{from[0] + reach * n[0] / length, from[1] + reach * n[1] / length, from[2] + reach * n[2] / length};
      // The centroid is rounded off the plane, by far less than any other
      // triangle is near it; the ray's far end must be on the normal's side.
      if (orient3d(a, b, c, to) <= 0)
        return 0;
      const RayParity parity = crossing_parity(s, shell, from, to, k);
      return parity == RayParity::degenerate ? 0 : parity == RayParity::odd ? 1 : -1;
    }

    /**
     * The physical volumes as region markers and names: each volume entity
     * of a physical volume names the region on its inner side of one of
     * its boundary triangles (RegionMarker::triangle), the side found by
     * inner_side() over the entity's boundary triangles, not by the
     * orientation signs of the geometry, which inner shells do not keep.
     */
    void
    add_physical_volumes(SurfaceMesh &s, const std::map<int, std::pair<std::size_t, std::size_t>> &triangles_of)
    {
      const auto [lo, hi] = bounding_box(s.points);
      const double reach = 2 * std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                         (hi[2] - lo[2]) * (hi[2] - lo[2]));
      gmsh::vectorpair groups;
      gmsh::model::getPhysicalGroups(groups, 3);
      s.region_names = physical_names(3);
      for (const auto &[dim, physical] : groups)
        {
          std::vector<int> entities;
          gmsh::model::getEntitiesForPhysicalGroup(dim, physical, entities);
          for (const int e : entities)
            {
              gmsh::vectorpair boundary;
              gmsh::model::getBoundary({{3, e}}, boundary, false, false, false);
              std::vector<std::size_t> shell;
              for (const auto &[d, surface] : boundary)
                if (const auto it = triangles_of.find(std::abs(surface)); it != triangles_of.end())
                  for (std::size_t k = it->second.first; k < it->second.second; ++k)
                    shell.push_back(k);
              for (std::size_t i = 0; i < shell.size() && i < 64; ++i)
                if (const int side = inner_side(s, shell, shell[i], reach); side != 0)
                  {
                    const auto &t = s.triangles[shell[i]];
                    RegionMarker m;
                    for (int k = 0; k < 3; ++k)
                      m.point[k] = (s.points[t[0]][k] + s.points[t[1]][k] + s.points[t[2]][k]) / 3;
                    m.id = physical;
                    m.triangle = static_cast<std::int64_t>(shell[i]);
                    m.side = side;
                    s.regions.push_back(m);
                    break;
                  }
            }
        }
    }

    /// The read itself, in the process that runs the SDK.
    SurfaceMesh
    read_with_sdk(const std::string &path, const int fd)
    {
      const std::lock_guard<std::mutex> lock(gmsh_lock);
      GmshSession session;
      try
        {
          // Through the descriptor that was checked: a file swapped in
          // after the check is not read.
          const std::string through = "/proc/self/fd/" + std::to_string(fd);
          gmsh::open(::access(through.c_str(), R_OK) == 0 ? through : path); // no /proc: by name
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
      std::map<int, std::pair<std::size_t, std::size_t>> triangles_of; // each surface entity's range
      for (const auto &[entity, tag] : tagged_surfaces())
        {
          const std::size_t first = s.triangles.size();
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
          triangles_of[entity] = {first, s.triangles.size()};
        }
      if (s.triangles.empty())
        throw InputError(path, 0, "the file has no surface triangles");
      for (std::size_t v = 0; v < s.points.size(); ++v)
        if (!std::isfinite(s.points[v][0]) || !std::isfinite(s.points[v][1]) || !std::isfinite(s.points[v][2]))
          throw InputError(path, 0, "vertex " + std::to_string(v) + " has a non-finite coordinate");
      s.tag_names = physical_names(2);
      add_physical_volumes(s, triangles_of);
      return s;
    }

    /// Writes all of @p n bytes, or returns false.
    bool
    put(const int fd, const void *data, std::size_t n)
    {
      const char *p = static_cast<const char *>(data);
      while (n > 0)
        {
          const ssize_t w = ::write(fd, p, n);
          if (w < 0 && errno == EINTR)
            continue;
          if (w <= 0)
            return false;
          p += w, n -= static_cast<std::size_t>(w);
        }
      return true;
    }

    /// The child's answer: a status byte, then the surface or the error.
    class Message
    {
    public:
      template <typename T>
      void
      add(const T &x)
      {
        const char *p = reinterpret_cast<const char *>(&x);
        bytes.insert(bytes.end(), p, p + sizeof(T));
      }
      void
      add(const std::string &s)
      {
        add(std::uint64_t(s.size()));
        bytes.insert(bytes.end(), s.begin(), s.end());
      }
      template <typename T>
      void
      add_all(const std::vector<T> &v)
      {
        add(std::uint64_t(v.size()));
        const char *p = reinterpret_cast<const char *>(v.data());
        bytes.insert(bytes.end(), p, p + v.size() * sizeof(T));
      }
      std::vector<char> bytes;
    };

    /// Reads back what Message wrote; any shortfall throws.
    class Reply
    {
    public:
      explicit Reply(std::vector<char> b)
        : bytes(std::move(b))
      {}
      template <typename T>
      T
      take()
      {
        T x;
        need(sizeof(T));
        std::memcpy(&x, bytes.data() + at, sizeof(T));
        at += sizeof(T);
        return x;
      }
      std::string
      take_string()
      {
        const auto n = take<std::uint64_t>();
        need(n);
        std::string s(bytes.data() + at, n);
        at += n;
        return s;
      }
      template <typename T>
      std::vector<T>
      take_all()
      {
        const auto n = take<std::uint64_t>();
        if (n > bytes.size() / sizeof(T))
          throw std::runtime_error("short reply");
        need(n * sizeof(T));
        std::vector<T> v(n);
        std::memcpy(v.data(), bytes.data() + at, n * sizeof(T));
        at += n * sizeof(T);
        return v;
      }

    private:
      void
      need(const std::uint64_t n) const
      {
        if (n > bytes.size() - at)
          throw std::runtime_error("short reply");
      }
      std::vector<char> bytes;
      std::size_t at = 0;
    };

    /// The child's exit code when the SDK's allocation failed.
    constexpr int out_of_memory = 42;

    /**
     * What the child may use: a damaged file can make the SDK allocate
     * gigabytes or loop (a mutation run found both), so the child gets CPU
     * time and memory in proportion to the file: 60 s plus 10 s per MB,
     * and 2 GB plus 200 bytes per byte of the file (Gmsh holds a surface
     * mesh in well under that).
     */
    struct ChildLimits
    {
      rlim_t cpu_seconds;
      rlim_t bytes;
    };

    ChildLimits
    limits_for(const int fd)
    {
      struct stat info;
      const rlim_t size = ::fstat(fd, &info) == 0 ? rlim_t(info.st_size) : 0;
      return {60 + 10 * (size >> 20), (rlim_t(2) << 30) + 200 * size};
    }

    void
    limit_child(const ChildLimits &l)
    {
      const struct rlimit cpu = {l.cpu_seconds, l.cpu_seconds + 1}, memory = {l.bytes, l.bytes};
      ::setrlimit(RLIMIT_CPU, &cpu);
      ::setrlimit(RLIMIT_AS, &memory);
    }

    /// The child: reads, answers on @p out, and ends without unwinding the parent's state.
    [[noreturn]] void
    read_in_child(const std::string &path, const int fd, const int out)
    {
      Message m;
      try
        {
          const SurfaceMesh s = read_with_sdk(path, fd);
          m.add(char(1));
          m.add_all(s.points);
          m.add_all(s.triangles);
          m.add_all(s.tags);
          m.add(std::uint64_t(s.tag_names.size()));
          for (const auto &[tag, name] : s.tag_names)
            m.add(tag), m.add(name);
          m.add_all(s.regions);
          m.add(std::uint64_t(s.region_names.size()));
          for (const auto &[id, name] : s.region_names)
            m.add(id), m.add(name);
        }
      catch (const InputError &e)
        {
          m.bytes.clear();
          m.add(char(0));
          m.add(std::uint64_t(e.line));
          m.add(e.problem);
        }
      catch (const std::bad_alloc &)
        {
          ::_exit(out_of_memory);
        }
      catch (const std::exception &e)
        {
          m.bytes.clear();
          m.add(char(0));
          m.add(std::uint64_t(0));
          m.add(std::string("the Gmsh reader failed: ") + e.what());
        }
      const bool sent = put(out, m.bytes.data(), m.bytes.size());
      ::_exit(sent ? 0 : 1);
    }

    /// Everything the child wrote until it closed its end.
    std::vector<char>
    collect(const int in)
    {
      std::vector<char> bytes;
      char buffer[1 << 16];
      for (;;)
        {
          const ssize_t r = ::read(in, buffer, sizeof buffer);
          if (r < 0 && errno == EINTR)
            continue;
          if (r <= 0)
            return bytes;
          bytes.insert(bytes.end(), buffer, buffer + r);
        }
    }

    SurfaceMesh
    decode(const std::string &path, std::vector<char> bytes)
    {
      Reply r(std::move(bytes));
      if (r.take<char>() == 0)
        {
          const auto line = r.take<std::uint64_t>();
          throw InputError(path, line, r.take_string());
        }
      SurfaceMesh s;
      s.points = r.take_all<Point3>();
      s.triangles = r.take_all<std::array<VertexId, 3>>();
      s.tags = r.take_all<int>();
      for (auto n = r.take<std::uint64_t>(); n > 0; --n)
        {
          const int tag = r.take<int>();
          s.tag_names[tag] = r.take_string();
        }
      s.regions = r.take_all<RegionMarker>();
      for (auto n = r.take<std::uint64_t>(); n > 0; --n)
        {
          const int id = r.take<int>();
          s.region_names[id] = r.take_string();
        }
      for (const auto &t : s.triangles)
        for (const VertexId v : t)
          if (v >= s.points.size())
            throw std::runtime_error("inconsistent reply");
      return s;
    }
  } // namespace

  SurfaceMesh
  read_gmsh_surface(const std::string &path)
  {
    require_regular_file(path);
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
      throw FileAccessError(path, std::string("cannot open the file: ") + std::strerror(errno));
    struct Closer
    {
      int fd;
      ~Closer()
      {
        ::close(fd);
      }
    } closer{fd};
    require_mesh_header(path, fd);
    int channel[2];
    if (::pipe2(channel, O_CLOEXEC) != 0)
      throw InputError(path, 0, std::string("cannot start the Gmsh reader: ") + std::strerror(errno));
    const ChildLimits limits = limits_for(fd);
    const pid_t child = ::fork();
    if (child < 0)
      {
        ::close(channel[0]), ::close(channel[1]);
        throw InputError(path, 0, std::string("cannot start the Gmsh reader: ") + std::strerror(errno));
      }
    if (child == 0)
      {
        ::close(channel[0]);
        limit_child(limits);
        read_in_child(path, fd, channel[1]);
      }
    ::close(channel[1]);
    std::vector<char> bytes = collect(channel[0]);
    ::close(channel[0]);
    int status = 0;
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR)
      ;
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
      throw InputError(path, 0,
                       "the Gmsh reader took more than its " + std::to_string(limits.cpu_seconds) +
                         " s of CPU time on this file: the file is damaged or not a mesh Gmsh can read");
    if (WIFEXITED(status) && WEXITSTATUS(status) == out_of_memory)
      throw InputError(path, 0,
                       "the Gmsh reader needed more than its " + std::to_string(limits.bytes >> 20) +
                         " MB of memory on this file: the file is damaged or not a mesh Gmsh can read");
    if (WIFSIGNALED(status))
      throw InputError(path, 0,
                       "the Gmsh reader failed on this file (it died of signal " + std::to_string(WTERMSIG(status)) +
                         ", " + strsignal(WTERMSIG(status)) + "): the file is damaged or not a mesh Gmsh can read");
    try
      {
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
          throw std::runtime_error("exit status");
        return decode(path, std::move(bytes));
      }
    catch (const InputError &)
      {
        throw;
      }
    catch (const std::exception &)
      {
        throw InputError(path, 0, "the Gmsh reader failed on this file without an answer");
      }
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
