#include "sdgfrac/store/outcome.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace sdgfrac::store {

BulkData bulk_from_result(const RealisationResult& result) {
  BulkData b;
  const auto& m = result.mesh;
  b.vertices.reserve(2 * m.vertices.size());
  for (const auto& p : m.vertices) {
    b.vertices.push_back(p.x());
    b.vertices.push_back(p.y());
  }
  b.triangles.reserve(3 * m.triangles.size());
  for (const auto& t : m.triangles)
    for (int v : t) b.triangles.push_back(v);
  b.edge_vertices.reserve(2 * m.edges.size());
  for (const auto& e : m.edges) {
    b.edge_vertices.push_back(e.vertices[0]);
    b.edge_vertices.push_back(e.vertices[1]);
    b.edge_tags.push_back(static_cast<std::int32_t>(e.tag));
  }
  b.strength = result.vertex_strength;
  for (const auto& e : result.cracks.edges) {
    b.crack_edges.push_back(e[0]);
    b.crack_edges.push_back(e[1]);
  }
  b.crack_damage = result.cracks.damage;
  b.crack_opening = result.cracks.opening;
  for (double t : result.cracks.damaged_at) b.crack_damaged_at.push_back(std::isfinite(t) ? t : -1.0);
  b.crack_perforation.assign(result.cracks.perforation.begin(), result.cracks.perforation.end());
  for (const auto& s : result.energy_history) {
    b.energy_time.push_back(s.time);
    b.energy_input_work.push_back(s.input_work);
    b.energy_kinetic.push_back(s.kinetic);
    b.energy_strain.push_back(s.strain);
    b.energy_dissipated.push_back(s.dissipated);
  }
  for (const auto& g : result.growth_events) {
    b.growth_edge.push_back(g.edge);
    b.growth_vertex.push_back(g.vertex);
    b.growth_from_vertex.push_back(g.from_vertex);
    b.growth_at_tip.push_back(g.at_tip ? 1 : 0);
    b.growth_time.push_back(g.time);
    b.growth_crack_angle.push_back(g.crack_angle);
    b.growth_misalignment.push_back(g.misalignment);
    b.growth_effective_stress.push_back(g.effective_stress);
  }
  for (const JumpDecision& d : result.jump_decisions) {
    b.jump_time.push_back(d.time);
    b.jump_limit.push_back(static_cast<std::int32_t>(d.limit));
    b.jump_landing.push_back(d.landing);
  }
  b.fields = result.field_snapshots;
  return b;
}

namespace {

class Writer {
 public:
  template <class T>
  void put(const T& x) {
    static_assert(std::is_trivially_copyable_v<T>);
    const char* p = reinterpret_cast<const char*>(&x);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void put(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  template <class T>
  void put(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    const char* p = reinterpret_cast<const char*>(v.data());
    bytes.insert(bytes.end(), p, p + v.size() * sizeof(T));
  }
  void put(const sdg::PointFields& f) {
    for (const auto* v : {&f.velocity, &f.strain, &f.stress, &f.strain_energy_density, &f.kinetic_energy_density})
      put(*v);
  }
  void put(const FieldSnapshot& s) {
    put(s.time);
    put(s.fields.cell);
    put(s.fields.corner);
    put(s.fields.vertex);
    put(s.crack_edges);
    put(s.crack_damage);
    put(s.crack_opening);
  }
  std::vector<char> bytes;
};

class Reader {
 public:
  explicit Reader(std::span<const char> b) : bytes_(b) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T x;
    need(sizeof(T));
    std::memcpy(&x, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return x;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s(bytes_.data() + pos_, n);
    pos_ += n;
    return s;
  }
  template <class T>
  std::vector<T> get_vector() {
    const auto n = get<std::uint64_t>();
    if (n > bytes_.size()) throw std::runtime_error("outcome message: bad array length");
    need(n * sizeof(T));
    std::vector<T> v(n);
    if (n) std::memcpy(v.data(), bytes_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return v;
  }
  sdg::PointFields get_point_fields() {
    sdg::PointFields f;
    for (auto* v : {&f.velocity, &f.strain, &f.stress, &f.strain_energy_density, &f.kinetic_energy_density})
      *v = get_vector<double>();
    return f;
  }
  FieldSnapshot get_field_snapshot() {
    FieldSnapshot s;
    s.time = get<double>();
    s.fields.cell = get_point_fields();
    s.fields.corner = get_point_fields();
    s.fields.vertex = get_point_fields();
    s.crack_edges = get_vector<std::array<int, 2>>();
    s.crack_damage = get_vector<double>();
    s.crack_opening = get_vector<double>();
    return s;
  }
  bool at_end() const { return pos_ == bytes_.size(); }

 private:
  void need(std::size_t n) const {
    if (pos_ + n > bytes_.size()) throw std::runtime_error("outcome message: truncated");
  }
  std::span<const char> bytes_;
  std::size_t pos_ = 0;
};

constexpr std::uint32_t magic = 0x5344474fu;  // "SDGO"

}  // namespace

std::vector<char> encode(const Outcome& o) {
  Writer w;
  w.put(magic);
  w.put(o.realisation_id);
  w.put<std::uint8_t>(o.ok ? 1 : 0);
  w.put(o.failure_reason);
  w.put(o.host);
  w.put<std::int32_t>(o.rank);
  w.put(o.started_at);
  w.put(o.finished_at);
  w.put(o.wall_time);
  w.put<std::uint64_t>(o.metrics.size());
  for (const auto& [name, value] : o.metrics) {
    w.put(name);
    w.put(value);
  }
  w.put<std::uint64_t>(o.perforations.size());
  for (const auto& p : o.perforations) {
    w.put<std::int32_t>(p.perforation);
    w.put<std::uint8_t>(p.active ? 1 : 0);
    w.put(p.fracture_length);
    w.put(p.radial_reach);
    w.put(p.activation_time);
  }
  w.put<std::uint8_t>(o.bulk ? 1 : 0);
  if (o.bulk) {
    const auto& b = *o.bulk;
    w.put(b.vertices);
    w.put(b.triangles);
    w.put(b.edge_vertices);
    w.put(b.edge_tags);
    w.put(b.strength);
    w.put(b.crack_edges);
    w.put(b.crack_damage);
    w.put(b.crack_opening);
    w.put(b.crack_damaged_at);
    w.put(b.crack_perforation);
    w.put(b.energy_time);
    w.put(b.energy_input_work);
    w.put(b.energy_kinetic);
    w.put(b.energy_strain);
    w.put(b.energy_dissipated);
    for (const auto* v : {&b.growth_edge, &b.growth_vertex, &b.growth_from_vertex, &b.growth_at_tip}) w.put(*v);
    for (const auto* v : {&b.growth_time, &b.growth_crack_angle, &b.growth_misalignment, &b.growth_effective_stress})
      w.put(*v);
    w.put(b.jump_time);
    w.put(b.jump_limit);
    w.put(b.jump_landing);
    w.put<std::uint64_t>(b.fields.size());
    for (const FieldSnapshot& f : b.fields) w.put(f);
  }
  return std::move(w.bytes);
}

Outcome decode(std::span<const char> bytes) {
  Reader r(bytes);
  if (r.get<std::uint32_t>() != magic) throw std::runtime_error("outcome message: bad magic");
  Outcome o;
  o.realisation_id = r.get<std::int64_t>();
  o.ok = r.get<std::uint8_t>() != 0;
  o.failure_reason = r.get_string();
  o.host = r.get_string();
  o.rank = r.get<std::int32_t>();
  o.started_at = r.get_string();
  o.finished_at = r.get_string();
  o.wall_time = r.get<double>();
  const auto nm = r.get<std::uint64_t>();
  if (nm > bytes.size()) throw std::runtime_error("outcome message: bad metric count");
  for (std::uint64_t i = 0; i < nm; ++i) {
    auto name = r.get_string();
    o.metrics.emplace_back(std::move(name), r.get<double>());
  }
  const auto np = r.get<std::uint64_t>();
  if (np > bytes.size()) throw std::runtime_error("outcome message: bad perforation count");
  for (std::uint64_t i = 0; i < np; ++i) {
    PerforationRow p;
    p.perforation = r.get<std::int32_t>();
    p.active = r.get<std::uint8_t>() != 0;
    p.fracture_length = r.get<double>();
    p.radial_reach = r.get<double>();
    p.activation_time = r.get<double>();
    o.perforations.push_back(p);
  }
  if (r.get<std::uint8_t>()) {
    BulkData b;
    b.vertices = r.get_vector<double>();
    b.triangles = r.get_vector<std::int32_t>();
    b.edge_vertices = r.get_vector<std::int32_t>();
    b.edge_tags = r.get_vector<std::int32_t>();
    b.strength = r.get_vector<double>();
    b.crack_edges = r.get_vector<std::int32_t>();
    b.crack_damage = r.get_vector<double>();
    b.crack_opening = r.get_vector<double>();
    b.crack_damaged_at = r.get_vector<double>();
    b.crack_perforation = r.get_vector<std::int32_t>();
    b.energy_time = r.get_vector<double>();
    b.energy_input_work = r.get_vector<double>();
    b.energy_kinetic = r.get_vector<double>();
    b.energy_strain = r.get_vector<double>();
    b.energy_dissipated = r.get_vector<double>();
    for (auto* v : {&b.growth_edge, &b.growth_vertex, &b.growth_from_vertex, &b.growth_at_tip})
      *v = r.get_vector<std::int32_t>();
    for (auto* v : {&b.growth_time, &b.growth_crack_angle, &b.growth_misalignment, &b.growth_effective_stress})
      *v = r.get_vector<double>();
    b.jump_time = r.get_vector<double>();
    b.jump_limit = r.get_vector<std::int32_t>();
    b.jump_landing = r.get_vector<double>();
    const auto ns = r.get<std::uint64_t>();
    if (ns > bytes.size()) throw std::runtime_error("outcome message: bad snapshot count");
    for (std::uint64_t i = 0; i < ns; ++i) b.fields.push_back(r.get_field_snapshot());
    o.bulk = std::move(b);
  }
  if (!r.at_end()) throw std::runtime_error("outcome message: trailing bytes");
  return o;
}

}  // namespace sdgfrac::store
