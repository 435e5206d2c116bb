#include "io/output/exodus_writer.hpp"

#include "core/error.hpp"

#include <exodusII.h>
#include <fmt/format.h>
#include <netcdf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace crumple::io {

namespace {

/// HDF5's chunk cache per variable of a NetCDF-4 file (NetCDF's default is 16 MB). Without one
/// (0) the small variables written a value per frame cost a rewrite of their chunk each time:
/// a run of 125,000 hex8 took 25 % longer.
constexpr std::size_t kChunkCacheBytes = std::size_t{1} << 20;

/// Ids must be positive; the file stores them in 32 bits when they fit, else in 64 bits.
void check_ids(std::span<const std::int64_t> values, const char* what, const std::string& path) {
  for (const std::int64_t v : values)
    if (v < 1)
      throw RunError(fmt::format("Exodus file {}: {} {} is not a positive id", path, what, v));
}

bool needs_64_bit_ids(const ExodusMesh& mesh) {
  constexpr std::int64_t int32_max = std::numeric_limits<std::int32_t>::max();
  const auto over = [&](std::span<const std::int64_t> v) {
    return std::any_of(v.begin(), v.end(), [&](std::int64_t id) { return id > int32_max; });
  };
  bool big = over(mesh.node_ids);
  for (const auto& b : mesh.blocks) big = big || b.id > int32_max || over(b.element_ids);
  return big;
}

/// Exodus takes names as `char*[]`; the strings must outlive the call.
std::vector<char*> c_names(std::vector<std::string>& names) {
  std::vector<char*> out;
  out.reserve(names.size());
  for (auto& n : names) out.push_back(n.data());
  return out;
}

void check_mesh(const ExodusMesh& mesh) {
  const std::size_t n = mesh.node_ids.size();
  if (mesh.x.size() != n || mesh.y.size() != n || mesh.z.size() != n)
    throw std::invalid_argument(fmt::format("ExodusMesh: {} node ids but {}/{}/{} coordinates", n,
                                            mesh.x.size(), mesh.y.size(), mesh.z.size()));
  std::set<std::int64_t> ids;
  for (const auto& b : mesh.blocks) {
    if (!ids.insert(b.id).second)
      throw std::invalid_argument(fmt::format("ExodusMesh: duplicate block id {}", b.id));
    if (b.nodes_per_element <= 0 ||
        b.connectivity.size() !=
            static_cast<std::size_t>(b.nodes_per_element) * b.element_ids.size())
      throw std::invalid_argument(
          fmt::format("ExodusMesh: block {} has {} elements but {} connectivity entries", b.id,
                      b.element_ids.size(), b.connectivity.size()));
    for (int c : b.connectivity)
      if (c < 0 || static_cast<std::size_t>(c) >= n)
        throw std::invalid_argument(
            fmt::format("ExodusMesh: block {} refers to node index {} of {}", b.id, c, n));
  }
}

} // namespace

ExodusWriter::ExodusWriter(const std::string& path, const ExodusMesh& mesh,
                           std::vector<std::string> global_vars,
                           std::vector<std::string> nodal_vars,
                           std::vector<std::string> element_vars, ExodusFormat format)
    : path_(path), global_vars_(std::move(global_vars)), nodal_vars_(std::move(nodal_vars)),
      element_vars_(std::move(element_vars)) {
  check_mesh(mesh);
  int comp_ws = sizeof(double); // the caller's arrays
  int io_ws = format.single_precision ? static_cast<int>(sizeof(float)) : sizeof(double);
  // Ids above 2^31 - 1 are stored as 64-bit integers, which only the NetCDF-4 format holds.
  ids64_ = needs_64_bit_ids(mesh);
  int mode = format.compression > 0 || ids64_ ? EX_CLOBBER | EX_NETCDF4 | EX_NOCLASSIC
                                              : EX_CLOBBER | EX_LARGE_MODEL;
  if (ids64_) mode |= EX_ALL_INT64_DB | EX_MAPS_INT64_API | EX_IDS_INT64_API;
  if (mode & EX_NETCDF4) {
    // Every frame of a variable is written once: HDF5's chunk cache, at NetCDF's default of
    // 16 MB per variable, fills with frames already written and only takes memory (250 MB at
    // the end of a run of 125,000 hex8, when results.e is compressed). Chunks larger than the
    // cache are written directly.
    if (const int rc = nc_set_chunk_cache(kChunkCacheBytes, 1009, 1.0f); rc != NC_NOERR)
      throw RunError(
          fmt::format("Exodus file {}: cannot set the chunk cache: {}", path_, nc_strerror(rc)));
  }
  exoid_ = ex_create(path_.c_str(), mode, &comp_ws, &io_ws);
  if (exoid_ < 0) {
    exoid_ = -1;
    check(-1, "create");
  }
  try {
    if (format.compression > 0) {
      check(ex_set_option(exoid_, EX_OPT_COMPRESSION_LEVEL, std::min(format.compression, 9)),
            "set the compression level");
      check(ex_set_option(exoid_, EX_OPT_COMPRESSION_SHUFFLE, 1), "set byte shuffling");
    }
    // Part titles run to 70 characters in LS-DYNA decks; the Exodus default keeps 32.
    std::size_t longest = MAX_NAME_LENGTH;
    for (const auto& b : mesh.blocks) longest = std::max(longest, b.name.size());
    for (const auto* names : {&global_vars_, &nodal_vars_, &element_vars_})
      for (const auto& n : *names) longest = std::max(longest, n.size());
    check(ex_set_max_name_length(exoid_, static_cast<int>(std::min<std::size_t>(longest, 255))),
          "set the name length");
    write_mesh(mesh);
    write_variable_names();
    check(ex_update(exoid_), "flush the mesh");
  } catch (...) {
    ex_close(exoid_);
    exoid_ = -1;
    throw;
  }
}

ExodusWriter::~ExodusWriter() {
  if (exoid_ >= 0) ex_close(exoid_);
}

void ExodusWriter::check(int status, const char* action) const {
  if (status >= 0) return;
  const char* msg = nullptr;
  const char* func = nullptr;
  int code = 0;
  ex_get_err(&msg, &func, &code);
  throw RunError(fmt::format("Exodus file {}: cannot {}: {} ({}, error {})", path_, action,
                             msg && *msg ? msg : "unknown error", func && *func ? func : "exodus",
                             code));
}

void ExodusWriter::write_mesh(const ExodusMesh& mesh) {
  num_nodes_ = mesh.node_ids.size();
  std::size_t num_elems = 0;
  for (const auto& b : mesh.blocks) num_elems += b.element_ids.size();

  const std::string title = mesh.title.substr(0, MAX_LINE_LENGTH);
  check(ex_put_init(exoid_, title.c_str(), 3, static_cast<int64_t>(num_nodes_),
                    static_cast<int64_t>(num_elems), static_cast<int64_t>(mesh.blocks.size()), 0,
                    0),
        "write the header");

  std::vector<std::string> coord_names{"x", "y", "z"};
  check(ex_put_coord_names(exoid_, c_names(coord_names).data()), "write coordinate names");
  check(ex_put_coord(exoid_, mesh.x.data(), mesh.y.data(), mesh.z.data()), "write coordinates");
  // The id maps in the file's integer width (the API's, set at create).
  const auto put_map = [&](ex_entity_type type, const std::vector<std::int64_t>& ids,
                           const char* what) {
    check_ids(ids, what, path_);
    if (ids64_) {
      check(ex_put_id_map(exoid_, type, ids.data()), "write an id map");
    } else {
      const std::vector<int> narrow(ids.begin(), ids.end());
      check(ex_put_id_map(exoid_, type, narrow.data()), "write an id map");
    }
  };
  put_map(EX_NODE_MAP, mesh.node_ids, "node id");

  std::vector<std::int64_t> element_ids;
  element_ids.reserve(num_elems);
  std::vector<std::string> block_names;
  for (const auto& b : mesh.blocks) {
    const auto n = static_cast<int64_t>(b.element_ids.size());
    check(
        ex_put_block(exoid_, EX_ELEM_BLOCK, b.id, b.type.c_str(), n, b.nodes_per_element, 0, 0, 0),
        "write an element block");
    if (n > 0) {
      // LS-DYNA and Exodus number the hexahedron's corners alike; Exodus counts nodes from 1.
      std::vector<int> conn(b.connectivity.size());
      std::transform(b.connectivity.begin(), b.connectivity.end(), conn.begin(),
                     [](int c) { return c + 1; });
      check(ex_put_conn(exoid_, EX_ELEM_BLOCK, b.id, conn.data(), nullptr, nullptr),
            "write element connectivity");
    }
    element_ids.insert(element_ids.end(), b.element_ids.begin(), b.element_ids.end());
    block_names.push_back(b.name.empty() ? fmt::format("part_{}", b.id) : b.name);
    block_ids_.push_back(b.id);
    block_sizes_.push_back(b.element_ids.size());
    block_vars_.push_back(b.variables);
  }
  if (!mesh.blocks.empty()) {
    check(ex_put_names(exoid_, EX_ELEM_BLOCK, c_names(block_names).data()), "write block names");
    put_map(EX_ELEM_MAP, element_ids, "element id");
  }
}

void ExodusWriter::write_variable_names() {
  const auto put = [this](ex_entity_type type, std::vector<std::string> names, const char* what) {
    if (names.empty()) return;
    check(ex_put_variable_param(exoid_, type, static_cast<int>(names.size())), what);
    check(
        ex_put_variable_names(exoid_, type, static_cast<int>(names.size()), c_names(names).data()),
        what);
  };
  put(EX_GLOBAL, global_vars_, "write global variable names");
  put(EX_NODAL, nodal_vars_, "write nodal variable names");
  put(EX_ELEM_BLOCK, element_vars_, "write element variable names");
  if (!element_vars_.empty() && !block_ids_.empty()) {
    // Every variable on every block, except blocks without elements, which hold no values.
    std::vector<int> table;
    for (std::size_t b = 0; b < block_ids_.size(); ++b)
      for (std::size_t k = 0; k < element_vars_.size(); ++k)
        table.push_back(block_sizes_[b] > 0 && has_var(b, k) ? 1 : 0);
    check(ex_put_truth_table(exoid_, EX_ELEM_BLOCK, static_cast<int>(block_ids_.size()),
                             static_cast<int>(element_vars_.size()), table.data()),
          "write the element variable truth table");
  }
}

void ExodusWriter::write_step(double time, std::span<const double> global,
                              const std::vector<std::span<const double>>& nodal,
                              const std::vector<std::vector<std::span<const double>>>& element) {
  if (exoid_ < 0)
    throw std::invalid_argument(fmt::format("Exodus file {}: write_step after close", path_));
  if (global.size() != global_vars_.size())
    throw std::invalid_argument(fmt::format("Exodus file {}: {} global values for {} variables",
                                            path_, global.size(), global_vars_.size()));
  if (nodal.size() != nodal_vars_.size())
    throw std::invalid_argument(fmt::format("Exodus file {}: {} nodal fields for {} variables",
                                            path_, nodal.size(), nodal_vars_.size()));
  for (std::size_t k = 0; k < nodal.size(); ++k)
    if (nodal[k].size() != num_nodes_)
      throw std::invalid_argument(fmt::format("Exodus file {}: nodal variable {} has {} values "
                                              "for {} nodes",
                                              path_, nodal_vars_[k], nodal[k].size(), num_nodes_));
  if (element.size() != block_ids_.size() && !(element.empty() && element_vars_.empty()))
    throw std::invalid_argument(fmt::format("Exodus file {}: element values for {} blocks of {}",
                                            path_, element.size(), block_ids_.size()));
  for (std::size_t b = 0; b < element.size(); ++b) {
    if (element[b].size() != element_vars_.size())
      throw std::invalid_argument(
          fmt::format("Exodus file {}: block {} has {} element fields for {} variables", path_,
                      block_ids_[b], element[b].size(), element_vars_.size()));
    for (std::size_t k = 0; k < element[b].size(); ++k)
      if (has_var(b, k) && element[b][k].size() != block_sizes_[b])
        throw std::invalid_argument(fmt::format(
            "Exodus file {}: element variable {} has {} values for the {} elements "
            "of block {}",
            path_, element_vars_[k], element[b][k].size(), block_sizes_[b], block_ids_[b]));
  }

  const int step = steps_ + 1; // Exodus counts time steps from 1
  check(ex_put_time(exoid_, step, &time), "write the time");
  if (!global.empty())
    check(ex_put_var(exoid_, step, EX_GLOBAL, 1, 0, static_cast<int64_t>(global.size()),
                     global.data()),
          "write global variables");
  for (std::size_t k = 0; k < nodal.size(); ++k)
    check(ex_put_var(exoid_, step, EX_NODAL, static_cast<int>(k + 1), 1,
                     static_cast<int64_t>(num_nodes_), nodal[k].data()),
          "write a nodal variable");
  for (std::size_t b = 0; b < element.size(); ++b) {
    if (block_sizes_[b] == 0) continue;
    for (std::size_t k = 0; k < element[b].size(); ++k)
      if (has_var(b, k))
        check(ex_put_var(exoid_, step, EX_ELEM_BLOCK, static_cast<int>(k + 1), block_ids_[b],
                         static_cast<int64_t>(block_sizes_[b]), element[b][k].data()),
              "write an element variable");
  }
  check(ex_update(exoid_), "flush a time step");
  steps_ = step;
}

void ExodusWriter::copy_steps(const std::string& from, int steps, std::span<const double> times) {
  if (steps <= 0) return;
  int comp_ws = sizeof(double);
  int io_ws = 0;
  float version = 0.0f;
  const int id = ex_open(from.c_str(), EX_READ, &comp_ws, &io_ws, &version);
  const auto fail = [&](const std::string& why) {
    return RunError(fmt::format("cannot keep the frames of {}: {}", from, why));
  };
  if (id < 0) throw fail("it does not open as an Exodus file (damaged when the run was killed?)");
  struct Closer {
    int id;
    ~Closer() { ex_close(id); }
  } closer{id};
  const auto count = [&](ex_entity_type type) {
    int n = 0;
    return ex_get_variable_param(id, type, &n) < 0 ? -1 : n;
  };
  const int have = static_cast<int>(ex_inquire_int(id, EX_INQ_TIME));
  if (have < steps)
    throw fail(fmt::format("it has {} frames, the dump was written after {}", have, steps));
  if (ex_inquire_int(id, EX_INQ_NODES) != static_cast<int64_t>(num_nodes_) ||
      ex_inquire_int(id, EX_INQ_ELEM_BLK) != static_cast<int64_t>(block_ids_.size()) ||
      count(EX_GLOBAL) != static_cast<int>(global_vars_.size()) ||
      count(EX_NODAL) != static_cast<int>(nodal_vars_.size()) ||
      count(EX_ELEM_BLOCK) != static_cast<int>(element_vars_.size()))
    throw fail("its mesh or variables are not those of this run");
  std::vector<double> global(global_vars_.size());
  std::vector<std::vector<double>> nodal(nodal_vars_.size(), std::vector<double>(num_nodes_));
  // Buffers for the variables each block stores only (a solid block has none of the shells').
  std::vector<std::vector<std::vector<double>>> element(block_ids_.size());
  for (std::size_t b = 0; b < block_ids_.size(); ++b) {
    element[b].resize(element_vars_.size());
    for (std::size_t k = 0; k < element_vars_.size(); ++k)
      if (has_var(b, k)) element[b][k].resize(block_sizes_[b]);
  }
  for (int s = 1; s <= steps; ++s) {
    double time = 0.0;
    bool ok = ex_get_time(id, s, &time) >= 0;
    if (ok && !global.empty())
      ok = ex_get_var(id, s, EX_GLOBAL, 1, 0, static_cast<int64_t>(global.size()), global.data()) >=
           0;
    for (std::size_t k = 0; ok && k < nodal.size(); ++k)
      ok = ex_get_var(id, s, EX_NODAL, static_cast<int>(k + 1), 1, static_cast<int64_t>(num_nodes_),
                      nodal[k].data()) >= 0;
    std::vector<std::span<const double>> nodal_spans(nodal.begin(), nodal.end());
    std::vector<std::vector<std::span<const double>>> element_spans(block_ids_.size());
    for (std::size_t b = 0; ok && b < block_ids_.size(); ++b)
      for (std::size_t k = 0; ok && k < element_vars_.size(); ++k) {
        const bool stored = block_sizes_[b] > 0 && has_var(b, k);
        if (stored)
          ok = ex_get_var(id, s, EX_ELEM_BLOCK, static_cast<int>(k + 1), block_ids_[b],
                          static_cast<int64_t>(block_sizes_[b]), element[b][k].data()) >= 0;
        element_spans[b].emplace_back(element[b][k].data(), has_var(b, k) ? block_sizes_[b] : 0);
      }
    if (!ok) throw fail(fmt::format("frame {} of {} does not read", s, have));
    if (static_cast<std::size_t>(s) <= times.size() &&
        !(std::fabs(time - times[s - 1]) <= 1e-6 * std::fabs(times[s - 1])))
      throw fail(fmt::format("frame {} holds the time {:g}, it was written at {:g}: the file is "
                             "damaged",
                             s, time, times[s - 1]));
    write_step(time, global, nodal_spans, element_spans);
  }
}

void ExodusWriter::close() {
  if (exoid_ < 0) return;
  const int id = exoid_;
  exoid_ = -1;
  check(ex_close(id), "close");
}

} // namespace crumple::io
