#include <intact/io/read_ply.h>
#include <intact/io/triangulate_polygon.h>

#include "io/line_reader.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace intact
{
  namespace
  {
    enum class Type
    {
      int8,
      uint8,
      int16,
      uint16,
      int32,
      uint32,
      float32,
      float64,
    };

    bool
    type_of(const std::string &name, Type &type)
    {
      static const std::pair<const char *, Type> names[] = {
        {"char", Type::int8},     {"int8", Type::int8},       {"uchar", Type::uint8},   {"uint8", Type::uint8},
        {"short", Type::int16},   {"int16", Type::int16},     {"ushort", Type::uint16}, {"uint16", Type::uint16},
        {"int", Type::int32},     {"int32", Type::int32},     {"uint", Type::uint32},   {"uint32", Type::uint32},
        {"float", Type::float32}, {"float32", Type::float32}, {"double", Type::float64}, {"float64", Type::float64}};
      for (const auto &[n, t] : names)
        if (name == n)
          {
            type = t;
            return true;
          }
      return false;
    }

    std::size_t
    size_of(const Type t)
    {
      constexpr std::size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
      return sizes[static_cast<int>(t)];
    }

    struct Property
    {
      std::string name;
      Type type = Type::float32;
      bool list = false;
      Type count_type = Type::uint8;
    };

    struct Element
    {
      std::string name;
      long long count = 0;
      std::vector<Property> properties;
    };

    enum class Encoding
    {
      ascii,
      little_endian,
      big_endian,
    };

    struct Header
    {
      Encoding encoding = Encoding::ascii;
      std::vector<Element> elements;
      std::size_t lines = 0;
    };

    Header
    read_header(const std::string &path, std::istream &in)
    {
      Header h;
      std::string line;
      const auto fail = [&](const std::string &problem) { throw InputError(path, h.lines, problem); };
      if (!internal::read_bounded_line(in, line, path, h.lines + 1) || (++h.lines, line.substr(0, 3) != "ply"))
        throw InputError(path, 1, "not a PLY file (it does not start with 'ply')");
      bool format = false;
      while (internal::read_bounded_line(in, line, path, h.lines + 1))
        {
          ++h.lines;
          if (!line.empty() && line.back() == '\r')
            line.pop_back();
          std::istringstream s(line);
          std::string word;
          s >> word;
          if (word == "end_header")
            {
              if (!format)
                fail("the header has no format line");
              return h;
            }
          if (word == "comment" || word == "obj_info" || word.empty())
            continue;
          if (word == "format")
            {
              std::string kind;
              s >> kind;
              if (kind == "ascii")
                h.encoding = Encoding::ascii;
              else if (kind == "binary_little_endian")
                h.encoding = Encoding::little_endian;
              else if (kind == "binary_big_endian")
                h.encoding = Encoding::big_endian;
              else
                fail("unknown PLY format " + internal::quoted(kind));
              format = true;
            }
          else if (word == "element")
            {
              Element e;
              if (!(s >> e.name >> e.count) || e.count < 0)
                fail("expected 'element NAME COUNT'");
              h.elements.push_back(e);
            }
          else if (word == "property")
            {
              if (h.elements.empty())
                fail("a property before any element");
              Property p;
              std::string type;
              s >> type;
              if (type == "list")
                {
                  std::string count_type, item_type;
                  s >> count_type >> item_type;
                  p.list = true;
                  if (!type_of(count_type, p.count_type) || !type_of(item_type, p.type))
                    fail("unknown list types " + internal::quoted(count_type + " " + item_type));
                }
              else if (!type_of(type, p.type))
                fail("unknown property type " + internal::quoted(type));
              if (!(s >> p.name))
                fail("a property without a name");
              h.elements.back().properties.push_back(p);
            }
          else
            fail("unknown header keyword " + internal::quoted(word));
        }
      throw InputError(path, h.lines, "the file ends inside the header (no end_header)");
    }

    /// Values of the body, from text lines or from bytes.
    class Body
    {
    public:
      Body(const std::string &path, std::istream &in, const Encoding encoding, const std::size_t lines)
        : path_(path)
        , in_(in)
        , encoding_(encoding)
        , line_(lines)
      {}

      /// Starts element @p what (its name and index, for errors): a new line in ASCII.
      void
      start(const std::string &what)
      {
        what_ = what;
        if (encoding_ != Encoding::ascii)
          return;
        std::string text;
        do
          {
            if (!internal::read_bounded_line(in_, text, path_, line_ + 1))
              fail("the file ends before it");
            ++line_;
          }
        while (text.find_first_not_of(" \t\r") == std::string::npos);
        tokens_.clear();
        tokens_.str(text);
      }

      double
      value(const Type t)
      {
        if (encoding_ == Encoding::ascii)
          {
            std::string token;
            double x = 0;
            if (!(tokens_ >> token))
              fail("it has too few values");
            const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), x);
            if (error != std::errc() || end != token.data() + token.size())
              fail(internal::quoted(token) + " is not a number");
            return x;
          }
        unsigned char b[8];
        const std::size_t n = size_of(t);
        if (!in_.read(reinterpret_cast<char *>(b), static_cast<std::streamsize>(n)))
          fail("the file ends inside it (truncated)");
        if ((encoding_ == Encoding::big_endian) != (std::endian::native == std::endian::big))
          for (std::size_t i = 0; i < n / 2; ++i)
            std::swap(b[i], b[n - 1 - i]);
        return decode(t, b);
      }

      [[noreturn]] void
      fail(const std::string &problem) const
      {
        throw InputError(path_, encoding_ == Encoding::ascii ? line_ : 0, what_ + ": " + problem);
      }

    private:
      static double
      decode(const Type t, const unsigned char *b)
      {
        switch (t)
          {
            case Type::int8:
              return static_cast<std::int8_t>(b[0]);
            case Type::uint8:
              return b[0];
            case Type::int16:
              return copy<std::int16_t>(b);
            case Type::uint16:
              return copy<std::uint16_t>(b);
            case Type::int32:
              return copy<std::int32_t>(b);
            case Type::uint32:
              return copy<std::uint32_t>(b);
            case Type::float32:
              return copy<float>(b);
            case Type::float64:
              return copy<double>(b);
          }
        return 0;
      }

      template <typename T>
      static T
      copy(const unsigned char *b)
      {
        T x;
        std::memcpy(&x, b, sizeof(T));
        return x;
      }

      const std::string &path_;
      std::istream &in_;
      Encoding encoding_;
      std::size_t line_;
      std::string what_;
      std::istringstream tokens_;
    };

    /// A list length or index: a whole number in range, else an error.
    long long
    whole(Body &body, const double x, const char *what)
    {
      if (!(x >= 0) || x != std::floor(x) || x > 4294967295.0)
        body.fail(std::string(what) + " " + std::to_string(x) + " is not a valid index or count");
      return static_cast<long long>(x);
    }

    void
    read_element(const Element &e, Body &body, SurfaceMesh &s)
    {
      const bool vertex = e.name == "vertex", face = e.name == "face";
      for (long long i = 0; i < e.count; ++i)
        {
          body.start(e.name + " " + std::to_string(i) + " of " + std::to_string(e.count));
          Point3 p{0, 0, 0};
          std::vector<VertexId> polygon;
          for (const Property &q : e.properties)
            {
              if (!q.list)
                {
                  const double x = body.value(q.type);
                  if (vertex && (q.name == "x" || q.name == "y" || q.name == "z"))
                    p[q.name[0] - 'x'] = x;
                  continue;
                }
              const long long k = whole(body, body.value(q.count_type), "list length");
              const bool indices = face && (q.name == "vertex_indices" || q.name == "vertex_index");
              for (long long j = 0; j < k; ++j)
                {
                  const double x = body.value(q.type);
                  if (!indices)
                    continue;
                  const long long index = whole(body, x, "vertex index");
                  if (index >= static_cast<long long>(s.points.size()))
                    body.fail("it names vertex " + std::to_string(index) + " of " + std::to_string(s.points.size()));
                  polygon.push_back(static_cast<VertexId>(index));
                }
            }
          if (vertex)
            {
              if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
                body.fail("a non-finite coordinate " + to_string(p));
              s.points.push_back(p);
            }
          if (face)
            {
              std::string why;
              const auto triangles = triangulate_polygon(s.points, polygon, why);
              if (!triangles)
                body.fail(why);
              for (const auto &t : *triangles)
                {
                  s.triangles.push_back(t);
                  s.tags.push_back(0);
                  s.polygon_of.push_back(static_cast<std::uint32_t>(i));
                }
            }
        }
    }

    /**
     * Refuses element counts the rest of the file cannot hold: each binary
     * item takes at least its scalar properties and list lengths, each
     * ASCII item at least two characters.  Without it a 300-byte file that
     * declares 10^18 items of an element without properties loops for
     * ages.
     */
    void
    check_counts(const std::string &path, std::istream &in, const Header &h)
    {
      const std::streampos here = in.tellg();
      in.seekg(0, std::ios::end);
      const auto left = static_cast<long double>(in.tellg() - here);
      in.seekg(here);
      long double needed = 0;
      for (const Element &e : h.elements)
        {
          long double item = 2;
          if (h.encoding != Encoding::ascii)
            {
              item = 0;
              for (const Property &p : e.properties)
                item += static_cast<long double>(size_of(p.list ? p.count_type : p.type));
            }
          if (e.count > 0 && item == 0)
            throw InputError(path, 0, "element '" + e.name.substr(0, 40) + "' declares " + std::to_string(e.count) +
                                        " items but has no properties");
          needed += item * static_cast<long double>(e.count);
          if (needed > left)
            throw InputError(path, 0,
                             "element '" + e.name.substr(0, 40) + "' declares " + std::to_string(e.count) +
                               " items, more than the " + std::to_string(static_cast<long long>(left)) +
                               " bytes after the header can hold");
        }
    }
  } // namespace

  SurfaceMesh
  read_ply(const std::string &path)
  {
    require_regular_file(path);
    std::ifstream in(path, std::ios::binary);
    if (!in)
      throw FileAccessError(path, "cannot open the file");
    const Header h = read_header(path, in);
    bool has_vertex = false, has_face = false;
    for (const Element &e : h.elements)
      {
        if (e.name == "vertex")
          {
            bool x = false, y = false, z = false;
            for (const Property &p : e.properties)
              x |= p.name == "x", y |= p.name == "y", z |= p.name == "z";
            if (!x || !y || !z)
              throw InputError(path, 0, "the vertex element lacks x, y or z");
            for (const Property &p : e.properties)
              if (p.list && (p.name == "x" || p.name == "y" || p.name == "z"))
                throw InputError(path, 0, "vertex property " + p.name + " is a list; a coordinate must be one number");
            has_vertex = true;
          }
        if (e.name == "face")
          {
            if (!has_vertex)
              throw InputError(path, 0, "the face element comes before the vertex element");
            has_face = true;
          }
      }
    if (!has_vertex || !has_face)
      throw InputError(path, 0, "a PLY surface needs a vertex and a face element");
    check_counts(path, in, h);
    SurfaceMesh s;
    Body body(path, in, h.encoding, h.lines);
    for (const Element &e : h.elements)
      read_element(e, body, s);
    return s;
  }
} // namespace intact
