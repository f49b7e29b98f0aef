#include "pipeline/io/ply.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <sstream>
#include <vector>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"

namespace aff {
namespace {

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Scalar> scalarFromName(const std::string& s) {
  if (s == "char" || s == "int8") return Scalar::Int8;
  if (s == "uchar" || s == "uint8") return Scalar::UInt8;
  if (s == "short" || s == "int16") return Scalar::Int16;
  if (s == "ushort" || s == "uint16") return Scalar::UInt16;
  if (s == "int" || s == "int32") return Scalar::Int32;
  if (s == "uint" || s == "uint32") return Scalar::UInt32;
  if (s == "float" || s == "float32") return Scalar::Float32;
  if (s == "double" || s == "float64") return Scalar::Float64;
  return std::nullopt;
}

std::size_t scalarSize(Scalar t) {
  switch (t) {
    case Scalar::Int8:
    case Scalar::UInt8:
      return 1;
    case Scalar::Int16:
    case Scalar::UInt16:
      return 2;
    case Scalar::Int32:
    case Scalar::UInt32:
    case Scalar::Float32:
      return 4;
    case Scalar::Float64:
      return 8;
  }
  return 0;
}

bool isInteger(Scalar t) { return t != Scalar::Float32 && t != Scalar::Float64; }

struct Property {
  std::string name;
  Scalar type = Scalar::Float32;
  bool isList = false;
  Scalar countType = Scalar::UInt8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
  bool fixedSize() const {
    for (const auto& p : properties)
      if (p.isList) return false;
    return true;
  }
  std::size_t stride() const {
    std::size_t s = 0;
    for (const auto& p : properties) s += scalarSize(p.type);
    return s;
  }
  /// The fewest bytes one entry can take: binary, fixed properties plus list lengths; ASCII, two
  /// characters per value.
  std::size_t minBytes(bool ascii) const {
    std::size_t s = 0;
    for (const auto& p : properties) s += ascii ? 2 : scalarSize(p.isList ? p.countType : p.type);
    return s;
  }
};

struct Header {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<Element> elements;
  std::size_t bodyOffset = 0;
  std::size_t lines = 0;  // header lines, so ASCII errors can give file line numbers
};

// What a vertex property means to the mesh.
enum class Role { Skip, X, Y, Z, NX, NY, NZ, R, G, B, A };

Role vertexRole(const std::string& n) {
  if (n == "x") return Role::X;
  if (n == "y") return Role::Y;
  if (n == "z") return Role::Z;
  if (n == "nx") return Role::NX;
  if (n == "ny") return Role::NY;
  if (n == "nz") return Role::NZ;
  if (n == "red" || n == "r" || n == "diffuse_red") return Role::R;
  if (n == "green" || n == "g" || n == "diffuse_green") return Role::G;
  if (n == "blue" || n == "b" || n == "diffuse_blue") return Role::B;
  if (n == "alpha" || n == "a") return Role::A;
  return Role::Skip;
}

std::vector<std::string> splitWords(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  std::string w;
  while (in >> w) words.push_back(w);
  return words;
}

Header parseHeader(const std::string& bytes, const std::string& name) {
  auto fail = [&](const std::string& what) -> Error { return Error(name + ": " + what); };
  if (bytes.compare(0, 3, "ply") != 0 || (bytes.size() > 3 && bytes[3] != '\n' && bytes[3] != '\r'))
    throw fail("not a PLY file (it does not start with 'ply')");
  Header header;
  bool haveFormat = false;
  std::size_t pos = 0;
  int lineNo = 0;
  while (true) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) throw fail("header has no end_header line");
    std::string line = bytes.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = end + 1;
    ++lineNo;
    const auto words = splitWords(line);
    const std::string where = "header line " + std::to_string(lineNo) + ": ";
    if (lineNo == 1) continue;  // "ply"
    if (words.empty() || words[0] == "comment" || words[0] == "obj_info") continue;
    if (words[0] == "end_header") break;
    if (words[0] == "format") {
      if (words.size() != 3) throw fail(where + "malformed format line '" + line + "'");
      if (words[1] == "ascii")
        header.format = PlyFormat::Ascii;
      else if (words[1] == "binary_little_endian")
        header.format = PlyFormat::BinaryLittleEndian;
      else if (words[1] == "binary_big_endian")
        header.format = PlyFormat::BinaryBigEndian;
      else
        throw fail("unsupported format '" + words[1] + "' (allowed: ascii, binary_little_endian, binary_big_endian)");
      if (words[2] != "1.0") throw fail("unsupported PLY version '" + words[2] + "' (allowed: 1.0)");
      haveFormat = true;
    } else if (words[0] == "element") {
      if (words.size() != 3) throw fail(where + "malformed element line '" + line + "'");
      Element e;
      e.name = words[1];
      const auto& c = words[2];
      auto [ptr, ec] = std::from_chars(c.data(), c.data() + c.size(), e.count);
      if (ec != std::errc() || ptr != c.data() + c.size())
        throw fail(where + "element '" + e.name + "' has an invalid count '" + c + "'");
      header.elements.push_back(std::move(e));
    } else if (words[0] == "property") {
      if (header.elements.empty()) throw fail(where + "property before any element");
      Property p;
      if (words.size() == 5 && words[1] == "list") {
        const auto count = scalarFromName(words[2]);
        const auto item = scalarFromName(words[3]);
        if (!count) throw fail(where + "unsupported list count type '" + words[2] + "'");
        if (!item) throw fail(where + "unsupported property type '" + words[3] + "'");
        if (!isInteger(*count)) throw fail(where + "list count type must be an integer type, not '" + words[2] + "'");
        p.isList = true;
        p.countType = *count;
        p.type = *item;
        p.name = words[4];
      } else if (words.size() == 3) {
        const auto t = scalarFromName(words[1]);
        if (!t) throw fail(where + "unsupported property type '" + words[1] + "'");
        p.type = *t;
        p.name = words[2];
      } else {
        throw fail(where + "malformed property line '" + line + "'");
      }
      header.elements.back().properties.push_back(std::move(p));
    } else {
      throw fail(where + "unknown header keyword '" + words[0] + "'");
    }
  }
  if (!haveFormat) throw fail("header has no format line");
  header.bodyOffset = pos;
  header.lines = std::size_t(lineNo);
  return header;
}

// Names the value being read; formatted only when an error is reported, never in the hot loop.
struct Where {
  const char* element;
  std::uint64_t index = 0;
  std::uint64_t count = 0;
  const std::string* property = nullptr;
  std::string str() const {
    const std::string e(element);
    if (e == "vertex" && property) return "property '" + *property + "' of vertex " + std::to_string(index);
    if (e == "face") return "face " + std::to_string(index) + " of " + std::to_string(count);
    return "element '" + e + "'";
  }
};

// Sequential reader over the body, binary or ASCII, that never reads past the end.
class BodyReader {
 public:
  BodyReader(const std::string& bytes, const Header& header, const std::string& name)
      : data_(bytes.data()),
        size_(bytes.size()),
        pos_(header.bodyOffset),
        format_(header.format),
        name_(name),
        line_(header.lines + 1) {}

  /// Reads one scalar as double. `what` describes the value for error messages.
  double read(Scalar type, const Where& what) {
    return format_ == PlyFormat::Ascii ? readAscii(type, what) : readBinary(type, what);
  }

  std::size_t remainingBytes() const { return size_ - pos_; }

  /// Reads a list length: a non-negative integer that cannot exceed what the rest of the file holds.
  std::uint64_t readCount(Scalar countType, Scalar itemType, const Where& what) {
    const double n = read(countType, what);
    if (!(n >= 0)) throw Error(name_ + ": " + what.str() + " has a negative list length");
    const double itemBytes = format_ == PlyFormat::Ascii ? 2.0 : double(scalarSize(itemType));
    if (n * itemBytes > double(remainingBytes()) + 1) truncated(what);
    return static_cast<std::uint64_t>(n);
  }

  /// Fails before allocating when `count` entries of at least `minBytes` each cannot fit in the rest.
  void checkCount(const std::string& element, std::uint64_t count, std::size_t minBytes) const {
    if (minBytes > 0 && count > remainingBytes() / minBytes + (format_ == PlyFormat::Ascii ? 1 : 0))
      throw Error(name_ + ": truncated: element '" + element + "' declares " + std::to_string(count) +
                  " entries but only " + std::to_string(remainingBytes()) +
                  " bytes remain (the count does not match the file size)");
  }

  /// After the last element: only whitespace may remain in ASCII, nothing in binary.
  void expectEnd() {
    if (format_ == PlyFormat::Ascii) {
      skipSpace();
      if (pos_ < size_)
        throw Error(name_ + ": unexpected data after the last element at line " + std::to_string(line_) +
                    " (element counts do not match the file)");
    } else if (pos_ < size_) {
      throw Error(name_ + ": " + std::to_string(size_ - pos_) +
                  " bytes after the last element (element counts do not match the file size)");
    }
  }

  void skipBytes(std::size_t n, const Where& what) {
    if (n > size_ - pos_) truncated(what);
    pos_ += n;
  }

  bool ascii() const { return format_ == PlyFormat::Ascii; }

  [[noreturn]] void truncated(const Where& what) const {
    throw Error(name_ + ": truncated: the file ends inside " + what.str());
  }

 private:
  double readBinary(Scalar type, const Where& what) {
    const std::size_t n = scalarSize(type);
    if (n > size_ - pos_) truncated(what);
    unsigned char raw[8];
    std::memcpy(raw, data_ + pos_, n);
    pos_ += n;
    if (format_ == PlyFormat::BinaryBigEndian) {
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(raw[i], raw[n - 1 - i]);
    }
    switch (type) {
      case Scalar::Int8: {
        std::int8_t v;
        std::memcpy(&v, raw, 1);
        return v;
      }
      case Scalar::UInt8:
        return raw[0];
      case Scalar::Int16: {
        std::int16_t v;
        std::memcpy(&v, raw, 2);
        return v;
      }
      case Scalar::UInt16: {
        std::uint16_t v;
        std::memcpy(&v, raw, 2);
        return v;
      }
      case Scalar::Int32: {
        std::int32_t v;
        std::memcpy(&v, raw, 4);
        return v;
      }
      case Scalar::UInt32: {
        std::uint32_t v;
        std::memcpy(&v, raw, 4);
        return v;
      }
      case Scalar::Float32: {
        float v;
        std::memcpy(&v, raw, 4);
        return v;
      }
      case Scalar::Float64: {
        double v;
        std::memcpy(&v, raw, 8);
        return v;
      }
    }
    return 0;
  }

  void skipSpace() {
    while (pos_ < size_ && std::isspace(static_cast<unsigned char>(data_[pos_]))) {
      if (data_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  double readAscii(Scalar type, const Where& what) {
    skipSpace();
    if (pos_ >= size_) truncated(what);
    const std::size_t start = pos_;
    while (pos_ < size_ && !std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    const std::string token(data_ + start, pos_ - start);
    // strtod accepts "nan" and "inf", which the caller then rejects with a precise message.
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size() || (isInteger(type) && (!std::isfinite(v) || v != std::floor(v))))
      throw Error(name_ + ": line " + std::to_string(line_) + ": expected " +
                  (isInteger(type) ? "an integer" : "a number") + " for " + what.str() + ", found '" + token + "'");
    return v;
  }

  const char* data_;
  std::size_t size_;
  std::size_t pos_;
  PlyFormat format_;
  const std::string& name_;
  std::size_t line_;
};

std::uint8_t toColorByte(double v, Scalar type) {
  double scaled = v;
  if (type == Scalar::Float32 || type == Scalar::Float64)
    scaled = v * 255.0;
  else if (type == Scalar::UInt16)
    scaled = v / 257.0;
  if (!(scaled >= 0)) scaled = 0;
  if (scaled > 255) scaled = 255;
  return static_cast<std::uint8_t>(std::lround(scaled));
}

// `scalars`, when given, receives the listed float properties (by name) of every vertex.
void readVertices(const Element& e, BodyReader& in, Mesh& mesh, const std::string& name,
                  std::vector<PlyScalar>* scalars = nullptr) {
  std::vector<int> scalarOf(e.properties.size(), -1);  // index into *scalars
  if (scalars)
    for (std::size_t s = 0; s < scalars->size(); ++s) {
      bool found = false;
      for (std::size_t k = 0; k < e.properties.size(); ++k)
        if (!e.properties[k].isList && e.properties[k].name == (*scalars)[s].name) {
          scalarOf[k] = int(s);
          found = true;
        }
      if (!found) throw Error(name + ": the vertex element has no '" + (*scalars)[s].name + "' property");
      (*scalars)[s].values.reserve(std::size_t(std::min<std::uint64_t>(e.count, 1u << 24)));
    }
  std::vector<Role> roles;
  bool has[11] = {};
  for (const auto& p : e.properties) {
    const Role r = p.isList ? Role::Skip : vertexRole(p.name);
    if (r != Role::Skip && has[static_cast<int>(r)])
      throw Error(name + ": vertex property '" + p.name + "' appears twice");
    has[static_cast<int>(r)] = true;
    roles.push_back(r);
  }
  for (const char* axis : {"x", "y", "z"})
    if (!has[static_cast<int>(vertexRole(axis))])
      throw Error(name + ": the vertex element has no '" + axis + "' property");
  const bool colors = has[int(Role::R)] && has[int(Role::G)] && has[int(Role::B)];
  const bool normals = has[int(Role::NX)] && has[int(Role::NY)] && has[int(Role::NZ)];
  if (!in.ascii() && e.fixedSize() && e.stride() > 0 && e.count > in.remainingBytes() / e.stride())
    throw Error(name + ": truncated: " + std::to_string(e.count) + " vertices need " +
                std::to_string(e.count * e.stride()) + " bytes but only " + std::to_string(in.remainingBytes()) +
                " remain (vertex count does not match the file size)");
  in.checkCount(e.name, e.count, e.minBytes(in.ascii()));
  mesh.positions.resize(e.count);
  if (colors) mesh.colors.assign(e.count, Rgba8{});
  if (normals) mesh.normals.resize(e.count);
  for (std::uint64_t i = 0; i < e.count; ++i) {
    Vec3f pos = Vec3f::Zero(), nrm = Vec3f::Zero();
    Rgba8 c;
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const Property& p = e.properties[k];
      const Where what{"vertex", i, e.count, &p.name};
      if (p.isList) {
        const auto n = in.readCount(p.countType, p.type, what);
        for (std::uint64_t j = 0; j < n; ++j) in.read(p.type, what);
        continue;
      }
      const double v = in.read(p.type, what);
      if (scalarOf[k] >= 0) (*scalars)[std::size_t(scalarOf[k])].values.push_back(float(v));
      switch (roles[k]) {
        case Role::X:
          pos.x() = float(v);
          break;
        case Role::Y:
          pos.y() = float(v);
          break;
        case Role::Z:
          pos.z() = float(v);
          break;
        case Role::NX:
          nrm.x() = float(v);
          break;
        case Role::NY:
          nrm.y() = float(v);
          break;
        case Role::NZ:
          nrm.z() = float(v);
          break;
        case Role::R:
          c.r = toColorByte(v, p.type);
          break;
        case Role::G:
          c.g = toColorByte(v, p.type);
          break;
        case Role::B:
          c.b = toColorByte(v, p.type);
          break;
        case Role::A:
          c.a = toColorByte(v, p.type);
          break;
        case Role::Skip:
          break;
      }
    }
    if (!pos.allFinite())
      throw Error(name + ": vertex " + std::to_string(i) + " has a non-finite coordinate (" + std::to_string(pos.x()) +
                  ", " + std::to_string(pos.y()) + ", " + std::to_string(pos.z()) + ")");
    mesh.positions[i] = pos;
    if (colors) mesh.colors[i] = c;
    if (normals) mesh.normals[i] = nrm;
  }
}

void readFaces(const Element& e, BodyReader& in, Mesh& mesh, std::uint64_t vertexCount, const std::string& name) {
  int indexProperty = -1;
  for (std::size_t k = 0; k < e.properties.size(); ++k) {
    const auto& p = e.properties[k];
    if (p.isList && (p.name == "vertex_indices" || p.name == "vertex_index")) indexProperty = int(k);
  }
  if (indexProperty < 0) throw Error(name + ": the face element has no 'vertex_indices' list property");
  if (!isInteger(e.properties[indexProperty].type))
    throw Error(name + ": face vertex indices must be integers, not floating point");
  in.checkCount(e.name, e.count, e.minBytes(in.ascii()));
  mesh.faces.reserve(e.count);
  std::vector<std::int64_t> corners;
  for (std::uint64_t f = 0; f < e.count; ++f) {
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const Property& p = e.properties[k];
      const Where what{"face", f, e.count, &p.name};
      if (!p.isList) {
        in.read(p.type, what);
        continue;
      }
      const std::uint64_t n = in.readCount(p.countType, p.type, what);
      if (int(k) != indexProperty) {
        for (std::uint64_t j = 0; j < n; ++j) in.read(p.type, what);
        continue;
      }
      // The first face wrong usually means the data before it is not what the header says (a
      // vertex count off by one shifts every byte after the vertices). Built only for a message.
      const auto hint = [&] {
        return f == 0 ? " (the first face: does the header's vertex count, " + std::to_string(vertexCount) +
                            ", match the vertex data?)"
                      : std::string();
      };
      if (n < 3)
        throw Error(name + ": face " + std::to_string(f) + " has " + std::to_string(n) +
                    " vertex indices (at least 3 needed)" + hint());
      corners.clear();
      for (std::uint64_t j = 0; j < n; ++j) {
        const double idx = in.read(p.type, what);
        // The index as read, not cast: a text index may have 40 digits.
        if (!(idx >= 0 && idx < double(vertexCount))) {
          char text[32];
          std::snprintf(text, sizeof text, "%.15g", idx);
          throw Error(name + ": face " + std::to_string(f) + " refers to vertex " + text + " but the file has " +
                      std::to_string(vertexCount) + " vertices" + hint());
        }
        corners.push_back(static_cast<std::int64_t>(idx));
      }
      for (std::size_t j = 1; j + 1 < corners.size(); ++j)
        mesh.faces.push_back({std::uint32_t(corners[0]), std::uint32_t(corners[j]), std::uint32_t(corners[j + 1])});
    }
  }
}

void skipElement(const Element& e, BodyReader& in) {
  // An element without properties holds nothing whatever its count: looping over a count of
  // billions would read nothing for hours.
  if (e.properties.empty()) return;
  if (!in.ascii() && e.fixedSize()) {
    in.checkCount(e.name, e.count, e.stride());
    in.skipBytes(e.count * e.stride(), Where{e.name.c_str()});
    return;
  }
  in.checkCount(e.name, e.count, e.minBytes(in.ascii()));
  const Where what{e.name.c_str()};
  for (std::uint64_t i = 0; i < e.count; ++i)
    for (const auto& p : e.properties) {
      const auto n = p.isList ? in.readCount(p.countType, p.type, what) : 1;
      for (std::uint64_t j = 0; j < n; ++j) in.read(p.type, what);
    }
}

}  // namespace

namespace {
Mesh parse(const std::string& bytes, const std::string& name, std::vector<PlyScalar>* scalars) {
  const Header header = parseHeader(bytes, name);
  BodyReader in(bytes, header, name);
  Mesh mesh;
  bool sawVertices = false;
  std::uint64_t vertexCount = 0;
  for (const Element& e : header.elements) {
    if (e.name == "vertex") {
      if (sawVertices) throw Error(name + ": more than one 'vertex' element");
      if (e.count > std::numeric_limits<std::uint32_t>::max())
        throw Error(name + ": too many vertices (" + std::to_string(e.count) + ")");
      readVertices(e, in, mesh, name, scalars);
      vertexCount = e.count;
      sawVertices = true;
    } else if (e.name == "face") {
      if (!sawVertices) throw Error(name + ": the 'face' element comes before the 'vertex' element");
      readFaces(e, in, mesh, vertexCount, name);
    } else {
      skipElement(e, in);
    }
  }
  if (!sawVertices) throw Error(name + ": no 'vertex' element");
  in.expectEnd();
  return mesh;
}

}  // namespace

Mesh parsePly(const std::string& bytes, const std::string& name) { return parse(bytes, name, nullptr); }

Mesh readPly(const std::filesystem::path& path) { return parsePly(readFile(path), path.string()); }

Mesh readPly(const std::filesystem::path& path, std::vector<PlyScalar>& scalars) {
  for (auto& s : scalars) s.values.clear();
  return parse(readFile(path), path.string(), &scalars);
}

std::string encodePly(const Mesh& mesh, const PlyWriteOptions& options) {
  const bool normals = mesh.normals.size() == mesh.positions.size() && !mesh.normals.empty();
  const bool ascii = options.format == PlyFormat::Ascii;
  const bool big = options.format == PlyFormat::BinaryBigEndian;
  std::ostringstream out;
  out << "ply\nformat " << (ascii ? "ascii" : big ? "binary_big_endian" : "binary_little_endian") << " 1.0\n";
  if (!options.comment.empty()) out << "comment " << options.comment << "\n";
  out << "element vertex " << mesh.positions.size() << "\n"
      << "property float x\nproperty float y\nproperty float z\n";
  if (normals) out << "property float nx\nproperty float ny\nproperty float nz\n";
  out << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"
      << "element face " << mesh.faces.size() << "\n"
      << "property list uchar int vertex_indices\nend_header\n";
  std::string body;
  auto put = [&](const void* p, std::size_t n) {
    const auto* c = static_cast<const char*>(p);
    if (big) {
      for (std::size_t i = n; i-- > 0;) body.push_back(c[i]);
    } else {
      body.append(c, n);
    }
  };
  const Rgba8 white{255, 255, 255, 255};
  if (ascii) {
    out.precision(9);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      const auto& p = mesh.positions[i];
      const Rgba8 c = mesh.hasColors() ? mesh.colors[i] : white;
      out << p.x() << ' ' << p.y() << ' ' << p.z();
      if (normals) out << ' ' << mesh.normals[i].x() << ' ' << mesh.normals[i].y() << ' ' << mesh.normals[i].z();
      out << ' ' << int(c.r) << ' ' << int(c.g) << ' ' << int(c.b) << ' ' << int(c.a) << '\n';
    }
    for (const auto& f : mesh.faces) out << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
    return out.str();
  }
  body.reserve(mesh.positions.size() * (normals ? 28 : 16) + mesh.faces.size() * 13);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) put(&mesh.positions[i][k], 4);
    if (normals)
      for (int k = 0; k < 3; ++k) put(&mesh.normals[i][k], 4);
    const Rgba8 c = mesh.hasColors() ? mesh.colors[i] : white;
    const std::uint8_t rgba[4] = {c.r, c.g, c.b, c.a};
    body.append(reinterpret_cast<const char*>(rgba), 4);
  }
  for (const auto& f : mesh.faces) {
    body.push_back(char(3));
    for (int k = 0; k < 3; ++k) {
      const auto idx = static_cast<std::int32_t>(f[k]);
      put(&idx, 4);
    }
  }
  return out.str() + body;
}

void writePointsPly(const std::filesystem::path& path, const std::vector<Vec3f>& positions,
                    const std::vector<PlyScalar>& scalars) {
  for (const auto& s : scalars)
    if (s.values.size() != positions.size())
      throw Error(path.string() + ": property '" + s.name + "' has " + std::to_string(s.values.size()) +
                  " values for " + std::to_string(positions.size()) + " points");
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\nelement vertex " << positions.size()
         << "\nproperty float x\nproperty float y\nproperty float z\n";
  for (const auto& s : scalars) header << "property float " << s.name << "\n";
  header << "end_header\n";
  std::string body;
  body.reserve(positions.size() * 4 * (3 + scalars.size()));
  for (std::size_t i = 0; i < positions.size(); ++i) {
    body.append(reinterpret_cast<const char*>(positions[i].data()), 12);
    for (const auto& s : scalars) body.append(reinterpret_cast<const char*>(&s.values[i]), 4);
  }
  writeFileAtomic(path, header.str() + body);
}

void writePly(const std::filesystem::path& path, const Mesh& mesh, const PlyWriteOptions& options) {
  writeFileAtomic(path, encodePly(mesh, options));
}

}  // namespace aff
