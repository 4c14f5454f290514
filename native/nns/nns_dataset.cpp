#include "nns/nns_dataset.hpp"

#include <bit>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <limits>

#include "file_io.hpp"

namespace lnslab::native {
namespace {

constexpr char kMagic[8] = {'L', 'N', 'S', 'N', 'N', 'S', 'D', 'S'};
constexpr std::size_t kRecordHead = 5;  // tag + payload length
constexpr int kMax16 = std::numeric_limits<std::uint16_t>::max();

// Appends little-endian values to a byte buffer.
class Bytes {
public:
    explicit Bytes(std::vector<std::uint8_t>& out) : out_(out) {}
    template <class T>
    void put(T value) {
        using U = std::make_unsigned_t<T>;
        const auto u = static_cast<U>(value);
        for (std::size_t i = 0; i < sizeof(T); ++i) out_.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
    }
    void put_f32(float v) { put(std::bit_cast<std::uint32_t>(v)); }
    void put_f64(double v) { put(std::bit_cast<std::uint64_t>(v)); }
    void put_string(const std::string& s) {
        put(static_cast<std::uint16_t>(s.size()));
        out_.insert(out_.end(), s.begin(), s.end());
    }

private:
    std::vector<std::uint8_t>& out_;
};

// Reads little-endian values from a byte range; every read past the end sets failed().
class Reader {
public:
    Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    template <class T>
    T get() {
        using U = std::make_unsigned_t<T>;
        if (!need(sizeof(T))) return T{};
        U u = 0;
        for (std::size_t i = 0; i < sizeof(T); ++i) u |= static_cast<U>(static_cast<U>(data_[at_ + i]) << (8 * i));
        at_ += sizeof(T);
        return static_cast<T>(u);
    }
    float get_f32() { return std::bit_cast<float>(get<std::uint32_t>()); }
    double get_f64() { return std::bit_cast<double>(get<std::uint64_t>()); }
    std::string get_string() {
        const auto n = get<std::uint16_t>();
        if (!need(n)) return {};
        std::string s(reinterpret_cast<const char*>(data_ + at_), n);
        at_ += n;
        return s;
    }
    template <class T>
    void get_array(std::vector<T>& out, std::size_t n) {
        out.resize(n);
        if (!need(n * sizeof(T))) return;
        for (std::size_t i = 0; i < n; ++i) out[i] = get<T>();
    }
    bool failed() const { return failed_; }
    bool at_end() const { return at_ == size_; }

private:
    bool need(std::size_t n) {
        if (failed_ || size_ - at_ < n) failed_ = true;
        return !failed_;
    }
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t at_ = 0;
    bool failed_ = false;
};

std::vector<std::uint8_t> header_bytes(const NnsDatasetHeader& h) {
    std::vector<std::uint8_t> out;
    Bytes b(out);
    b.put_string(h.map.name);
    b.put<std::int32_t>(h.map.width);
    b.put<std::int32_t>(h.map.height);
    b.put<std::int32_t>(h.map.free_cells);
    b.put<std::uint64_t>(h.map.hash);
    b.put<std::int32_t>(h.pooling.space);
    b.put<std::int32_t>(h.pooling.time);
    b.put<std::int32_t>(h.pooling.cutoff);
    b.put<std::int32_t>(h.dims.rows);
    b.put<std::int32_t>(h.dims.cols);
    b.put<std::int32_t>(h.dims.steps);
    b.put<std::int32_t>(h.agents);
    b.put<std::uint8_t>(h.setting == NnsSetting::kOri ? 1 : 0);
    b.put(static_cast<std::uint16_t>(h.source.strategies.size()));
    for (const std::string& s : h.source.strategies) b.put_string(s);
    b.put<std::int32_t>(h.source.min_size);
    b.put<std::int32_t>(h.source.max_size);
    b.put<std::int32_t>(h.source.count);
    b.put_string(h.replanner);
    b.put<std::int32_t>(h.runs);
    b.put_f64(h.run_time_cap);
    return out;
}

Status parse_header(Reader& r, NnsDatasetHeader& h) {
    h.map.name = r.get_string();
    h.map.width = r.get<std::int32_t>();
    h.map.height = r.get<std::int32_t>();
    h.map.free_cells = r.get<std::int32_t>();
    h.map.hash = r.get<std::uint64_t>();
    h.pooling.space = r.get<std::int32_t>();
    h.pooling.time = r.get<std::int32_t>();
    h.pooling.cutoff = r.get<std::int32_t>();
    h.dims.rows = r.get<std::int32_t>();
    h.dims.cols = r.get<std::int32_t>();
    h.dims.steps = r.get<std::int32_t>();
    h.agents = r.get<std::int32_t>();
    const auto setting = r.get<std::uint8_t>();
    h.setting = setting == 1 ? NnsSetting::kOri : NnsSetting::kUnified;
    const auto strategies = r.get<std::uint16_t>();
    h.source.strategies.clear();
    for (int i = 0; i < strategies && !r.failed(); ++i) h.source.strategies.push_back(r.get_string());
    h.source.min_size = r.get<std::int32_t>();
    h.source.max_size = r.get<std::int32_t>();
    h.source.count = r.get<std::int32_t>();
    h.replanner = r.get_string();
    h.runs = r.get<std::int32_t>();
    h.run_time_cap = r.get_f64();
    if (r.failed() || !r.at_end()) return Status::error("its header does not fit its length");
    if (setting > 1) return Status::error("its header has an unknown setting " + std::to_string(setting));
    if (h.dims.rows < 1 || h.dims.cols < 1 || h.dims.steps < 1 || h.dims.cells() > kMax16 || h.agents < 1 ||
        h.agents > kMax16 || h.runs < 1) {
        return Status::error("its header has impossible sizes");
    }
    return Status::ok();
}

bool same_source(const CandidateSource& a, const CandidateSource& b) {
    return a.strategies == b.strategies && a.min_size == b.min_size && a.max_size == b.max_size && a.count == b.count;
}

std::string source_text(const CandidateSource& s) {
    std::string text;
    for (const std::string& name : s.strategies) text += (text.empty() ? "" : "|") + name;
    text += " M " + std::to_string(s.min_size);
    if (s.max_size != s.min_size) text += "-" + std::to_string(s.max_size);
    return text + ", " + std::to_string(s.count) + " candidates";
}

// A scene or sample record's payload, checked against the header; false with `why` when it does
// not fit.
bool parse_scene(Reader& r, const NnsDatasetHeader& h, int expected_index, NnsDatasetScene& scene, std::string& why) {
    const auto n = static_cast<std::size_t>(h.agents) * static_cast<std::size_t>(h.dims.steps);
    const auto index = r.get<std::uint32_t>();
    scene.seed = r.get<std::uint64_t>();
    r.get_array(scene.shortest_cells, n);
    r.get_array(scene.obstacles, static_cast<std::size_t>(h.dims.cells()));
    if (r.failed() || !r.at_end()) return why = "a scene record does not fit its length", false;
    if (static_cast<int>(index) != expected_index) return why = "scene " + std::to_string(index) + " is out of order", false;
    for (const std::uint16_t c : scene.shortest_cells) {
        if (c >= h.dims.cells()) return why = "a scene has a cell outside the pooled grid", false;
    }
    return true;
}

bool parse_sample(Reader& r, const NnsDatasetHeader& h, int scene, NnsSample& s, std::string& why) {
    const auto n = static_cast<std::size_t>(h.agents) * static_cast<std::size_t>(h.dims.steps);
    const auto index = r.get<std::uint32_t>();
    s.scene = scene;
    s.iteration = static_cast<int>(r.get<std::uint32_t>());
    r.get_array(s.path_cells, n);
    const auto count = r.get<std::uint16_t>();
    std::vector<std::uint16_t> sizes;
    r.get_array(sizes, count);
    if (r.failed()) return why = "a sample record does not fit its length", false;
    s.offsets.assign(1, 0);
    for (const std::uint16_t size : sizes) {
        if (size == 0) return why = "a sample has an empty candidate", false;
        s.offsets.push_back(s.offsets.back() + size);
    }
    r.get_array(s.agents, s.offsets.back());
    s.labels.resize(count);
    for (float& label : s.labels) label = r.get_f32();
    if (r.failed() || !r.at_end()) return why = "a sample record does not fit its length", false;
    if (static_cast<int>(index) != scene) return why = "a sample of scene " + std::to_string(index) + " follows scene " + std::to_string(scene), false;
    for (const std::uint16_t c : s.path_cells) {
        if (c >= h.dims.cells()) return why = "a sample has a cell outside the pooled grid", false;
    }
    for (int k = 0; k < count; ++k) {
        const std::span<const std::uint16_t> agents = s.candidate(k);
        for (std::size_t j = 0; j < agents.size(); ++j) {
            if (agents[j] >= h.agents || (j > 0 && agents[j] <= agents[j - 1])) {
                return why = "a sample's candidate has agent ids out of range or order", false;
            }
        }
    }
    return true;
}

}  // namespace

NnsDatasetHeader make_nns_dataset_header(const Grid& grid, const std::string& map_name, int agents, NnsPooling pooling) {
    NnsDatasetHeader h;
    h.map = MapIdentity::of(grid, map_name);
    h.pooling = pooling;
    h.dims = nns_dims(grid, pooling);
    h.agents = agents;
    return h;
}

Status check_same_collection(const NnsDatasetHeader& a, const NnsDatasetHeader& b) {
    if (a.map.width != b.map.width || a.map.height != b.map.height || a.map.free_cells != b.map.free_cells ||
        a.map.hash != b.map.hash) {
        return Status::error("collected on map '" + b.map.name + "', not on '" + a.map.name + "'");
    }
    if (a.pooling.space != b.pooling.space || a.pooling.time != b.pooling.time || a.pooling.cutoff != b.pooling.cutoff) {
        return Status::error("collected with another pooling");
    }
    if (a.agents != b.agents) {
        return Status::error("collected with " + std::to_string(b.agents) + " agents, not " + std::to_string(a.agents));
    }
    if (a.setting != b.setting || !same_source(a.source, b.source)) {
        return Status::error("collected with candidates of " + source_text(b.source) + ", not " + source_text(a.source));
    }
    if (a.replanner != b.replanner || a.runs != b.runs) {
        return Status::error("labelled by " + std::to_string(b.runs) + " " + b.replanner + " replans per candidate, not " +
                             std::to_string(a.runs) + " " + a.replanner);
    }
    if (a.run_time_cap != b.run_time_cap) {
        return Status::error("labelled with replans capped at " + std::to_string(b.run_time_cap) + " s, not " +
                             std::to_string(a.run_time_cap) + " s");
    }
    return Status::ok();
}

Result<NnsDataset> read_nns_dataset(const std::string& path) {
    Result<std::string> text = read_text_file(path);
    if (!text.is_ok()) return text.status();
    const auto* data = reinterpret_cast<const std::uint8_t*>(text.value().data());
    const std::size_t size = text.value().size();
    const auto fail = [&](const std::string& why) { return Status::error(path + ": " + why); };
    if (size < sizeof kMagic || std::memcmp(data, kMagic, sizeof kMagic) != 0) {
        return fail("not an lnslab Neural-LNS dataset (made by lnslab collect)");
    }
    Reader top(data + sizeof kMagic, size - sizeof kMagic);
    const auto version = top.get<std::uint32_t>();
    const auto header_length = top.get<std::uint32_t>();
    if (top.failed()) return fail("truncated header");
    if (version != kNnsDatasetVersion) {
        return fail("dataset format version " + std::to_string(version) + ", this lnslab reads version " +
                    std::to_string(kNnsDatasetVersion));
    }
    std::size_t at = sizeof kMagic + 8;
    if (size - at < header_length) return fail("truncated header");
    NnsDataset out;
    Reader header(data + at, header_length);
    if (Status s = parse_header(header, out.header); !s.is_ok()) return fail(s.message());
    at += header_length;
    out.complete_bytes = static_cast<std::int64_t>(at);
    int open_scene = -1;  // the scene samples belong to, -1 before the first or after an end mark
    while (at < size) {
        if (size - at < kRecordHead) {
            out.warning = path + ": dropped a record cut short at byte " + std::to_string(at) + " (a collection stopped while writing)";
            break;
        }
        const char tag = static_cast<char>(data[at]);
        Reader head(data + at + 1, 4);
        const auto length = head.get<std::uint32_t>();
        if (size - at - kRecordHead < length) {
            out.warning = path + ": dropped a record cut short at byte " + std::to_string(at) + " (a collection stopped while writing)";
            break;
        }
        Reader r(data + at + kRecordHead, length);
        std::string why;
        const auto bad = [&] { return fail(why + " (byte " + std::to_string(at) + ")"); };
        if (tag == 'S') {
            NnsDatasetScene scene;
            if (!parse_scene(r, out.header, static_cast<int>(out.scenes.size()), scene, why)) return bad();
            out.scenes.push_back(std::move(scene));
            open_scene = static_cast<int>(out.scenes.size()) - 1;
        } else if (tag == 'X') {
            if (open_scene < 0) return why = "a sample outside a scene", bad();
            NnsSample sample;
            if (!parse_sample(r, out.header, open_scene, sample, why)) return bad();
            out.samples.push_back(std::move(sample));
            ++out.scenes[static_cast<std::size_t>(open_scene)].samples;
        } else if (tag == 'E') {
            const auto index = r.get<std::uint32_t>();
            const auto samples = r.get<std::uint32_t>();
            if (r.failed() || !r.at_end()) return why = "an end record does not fit its length", bad();
            if (open_scene < 0 || static_cast<int>(index) != open_scene ||
                static_cast<int>(samples) != out.scenes[static_cast<std::size_t>(open_scene)].samples) {
                return why = "an end record does not match its scene", bad();
            }
            out.scenes[static_cast<std::size_t>(open_scene)].complete = true;
            if (out.complete_scenes == open_scene) {
                out.complete_scenes = open_scene + 1;
                out.complete_bytes = static_cast<std::int64_t>(at + kRecordHead + length);
            }
            open_scene = -1;
        } else {
            return why = "unknown record", bad();
        }
        at += kRecordHead + length;
    }
    return out;
}

NnsDatasetWriter::NnsDatasetWriter(std::FILE* file, std::string path, const NnsDatasetHeader& header, int scenes)
    : file_(file), path_(std::move(path)), header_(header), scene_(scenes) {}

NnsDatasetWriter::NnsDatasetWriter(NnsDatasetWriter&& other) noexcept
    : file_(other.file_),
      path_(std::move(other.path_)),
      header_(std::move(other.header_)),
      scene_(other.scene_),
      scene_samples_(other.scene_samples_),
      buffer_(std::move(other.buffer_)) {
    other.file_ = nullptr;
}

NnsDatasetWriter::~NnsDatasetWriter() {
    if (file_ != nullptr) std::fclose(file_);
}

Result<NnsDatasetWriter> NnsDatasetWriter::create(const std::string& path, const NnsDatasetHeader& header) {
    if (header.dims.cells() > kMax16) {
        return Status::error("the pooled map has " + std::to_string(header.dims.cells()) +
                             " cells; the dataset stores cells in 16 bits (at most 65535): pool it more coarsely");
    }
    if (header.agents > kMax16) return Status::error("the dataset stores agent ids in 16 bits (at most 65535 agents)");
    errno = 0;
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (file == nullptr) return Status::error("cannot write '" + path + "': " + std::strerror(errno ? errno : EACCES));
    NnsDatasetWriter writer(file, path, header, 0);
    const std::vector<std::uint8_t> h = header_bytes(header);
    std::vector<std::uint8_t> head(kMagic, kMagic + sizeof kMagic);
    Bytes b(head);
    b.put(kNnsDatasetVersion);
    b.put(static_cast<std::uint32_t>(h.size()));
    head.insert(head.end(), h.begin(), h.end());
    if (std::fwrite(head.data(), 1, head.size(), file) != head.size() || std::fflush(file) != 0) {
        return Status::error("cannot write '" + path + "': write error");
    }
    return writer;
}

Result<NnsDatasetWriter> NnsDatasetWriter::resume(const std::string& path, const NnsDataset& dataset) {
    std::error_code ec;
    std::filesystem::resize_file(path, static_cast<std::uintmax_t>(dataset.complete_bytes), ec);
    if (ec) return Status::error("cannot resume '" + path + "': " + ec.message());
    errno = 0;
    std::FILE* file = std::fopen(path.c_str(), "ab");
    if (file == nullptr) return Status::error("cannot write '" + path + "': " + std::strerror(errno ? errno : EACCES));
    return NnsDatasetWriter(file, path, dataset.header, dataset.complete_scenes);
}

Status NnsDatasetWriter::write_record(char tag) {
    std::vector<std::uint8_t> head;
    Bytes b(head);
    b.put(static_cast<std::uint8_t>(tag));
    b.put(static_cast<std::uint32_t>(buffer_.size()));
    if (std::fwrite(head.data(), 1, head.size(), file_) != head.size() ||
        std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size() || std::fflush(file_) != 0) {
        return Status::error("cannot write '" + path_ + "': write error");
    }
    return Status::ok();
}

Status NnsDatasetWriter::check_input(const NnsInput& input) const {
    if (input.agents != header_.agents || input.dims.rows != header_.dims.rows || input.dims.cols != header_.dims.cols ||
        input.dims.steps != header_.dims.steps) {
        return Status::error("the state's agents or pooled grid differ from the dataset header's");
    }
    return Status::ok();
}

Status NnsDatasetWriter::begin_scene(std::uint64_t seed, const NnsInput& input) {
    if (Status s = check_input(input); !s.is_ok()) return s;
    buffer_.clear();
    Bytes b(buffer_);
    b.put(static_cast<std::uint32_t>(scene_));
    b.put(seed);
    for (const std::int32_t c : input.shortest_cells) b.put(static_cast<std::uint16_t>(c));
    for (const std::uint8_t o : input.obstacles) b.put(o);
    ++scene_;
    scene_samples_ = 0;
    return write_record('S');
}

Status NnsDatasetWriter::add_sample(int iteration, const NnsInput& input, const CandidateSet& candidates,
                                    std::span<const double> labels) {
    if (Status s = check_input(input); !s.is_ok()) return s;
    if (candidates.size() > kMax16) return Status::error("more than 65535 candidates in one state");
    buffer_.clear();
    Bytes b(buffer_);
    b.put(static_cast<std::uint32_t>(scene_ - 1));
    b.put(static_cast<std::uint32_t>(iteration));
    for (const std::int32_t c : input.path_cells) b.put(static_cast<std::uint16_t>(c));
    b.put(static_cast<std::uint16_t>(candidates.size()));
    for (int k = 0; k < candidates.size(); ++k) {
        if (candidates.agents(k).size() > static_cast<std::size_t>(kMax16)) return Status::error("a candidate of more than 65535 agents");
        b.put(static_cast<std::uint16_t>(candidates.agents(k).size()));
    }
    for (int k = 0; k < candidates.size(); ++k) {
        for (const int a : candidates.agents(k)) b.put(static_cast<std::uint16_t>(a));
    }
    for (int k = 0; k < candidates.size(); ++k) b.put_f32(static_cast<float>(labels[static_cast<std::size_t>(k)]));
    ++scene_samples_;
    return write_record('X');
}

Status NnsDatasetWriter::end_scene() {
    buffer_.clear();
    Bytes b(buffer_);
    b.put(static_cast<std::uint32_t>(scene_ - 1));
    b.put(static_cast<std::uint32_t>(scene_samples_));
    return write_record('E');
}

}  // namespace lnslab::native
