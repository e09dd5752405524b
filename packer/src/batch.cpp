// Many textures per run (packer/include/areal/packer/batch.hpp).
//
// Concurrency: `jobs` plain threads take entries in order from an atomic counter; each packs
// its file inside one shared tbb::task_arena, isolated, so a thread waiting on its own
// file's parallel loop never picks up another file's work (which could block on the memory
// gate while holding the first: a deadlock). The gate is taken outside the arena, by the
// plain thread, so a waiting file holds no TBB worker.
#include <areal/packer/batch.hpp>
#include <areal/packer/metadata.hpp>

#include <OpenImageIO/imageio.h>
#include <tbb/task_arena.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include <unistd.h>

namespace areal::packer {

namespace fs = std::filesystem;

namespace {

/// Bounds the estimated bytes of the files in flight. A request larger than the budget is
/// granted when nothing else runs, so every file eventually runs.
class MemoryGate {
  public:
    explicit MemoryGate(std::uint64_t budget) : m_budget(budget) {}
    std::uint64_t acquire(std::uint64_t bytes) {
        bytes = std::min(bytes, m_budget);
        std::unique_lock<std::mutex> lock(m_mutex);
        m_freed.wait(lock, [&] { return m_in_use == 0 || m_in_use + bytes <= m_budget; });
        m_in_use += bytes;
        return bytes;
    }
    void release(std::uint64_t bytes) {
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_in_use -= bytes;
        }
        m_freed.notify_all();
    }

  private:
    std::mutex m_mutex;
    std::condition_variable m_freed;
    std::uint64_t m_budget;
    std::uint64_t m_in_use = 0;
};

std::uint64_t default_memory_budget() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    if (pages <= 0 || page <= 0) return std::uint64_t(4) << 30;
    return std::uint64_t(pages) * std::uint64_t(page) / 2;
}

/// The working set a pack of `input` will need: its summed-area table (8 bytes per channel
/// per texel, SPEC.md 3.3) plus a margin for the strip buffers. Read from the header only.
/// Unreadable inputs estimate 0 (they fail fast); non-raster inputs a fixed 64 MiB.
std::uint64_t estimate_working_set(const std::string& input) {
    constexpr std::uint64_t MiB = std::uint64_t(1) << 20;
    std::string ext = fs::path(input).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".svg") return 64 * MiB;
    // Only regular files are opened: a FIFO would block here (issue 9); the pack refuses it.
    std::error_code ec;
    if (!fs::is_regular_file(input, ec)) return 0;
    auto in = OIIO::ImageInput::open(input);
    if (!in) {
        (void)OIIO::geterror();  // clear the thread's pending error; the pack reports it
        return 0;
    }
    const OIIO::ImageSpec& spec = in->spec();
    const std::uint64_t w = std::uint64_t(std::max(spec.width, 1));
    const std::uint64_t h = std::uint64_t(std::max(spec.height, 1));
    const std::uint64_t c = std::uint64_t(std::clamp(spec.nchannels, 1, 4));
    in->close();
    return (w + 1) * (h + 1) * c * 8 + (w + 1) * (h + 1) * c + 4 * MiB;
}

fs::file_time_type mtime_or_min(const std::string& path) {
    std::error_code ec;
    const fs::file_time_type t = fs::last_write_time(path, ec);
    return ec ? fs::file_time_type::min() : t;
}

/// --update: the output exists, is no older than any dependency and records the same key.
bool is_up_to_date(const std::string& output, const std::vector<std::string>& dependencies,
                   const std::string& key) {
    std::error_code ec;
    if (!fs::is_regular_file(output, ec)) return false;
    const fs::file_time_type out_time = mtime_or_min(output);
    for (const std::string& d : dependencies)
        if (mtime_or_min(d) > out_time) return false;
    try {
        for (const auto& [k, v] : read_metadata(output))
            if (k == META_BUILD_KEY) return v == key;
    } catch (const PackError&) {
        // Not a valid packed file (damaged, older layout): repack it.
    }
    return false;
}

void pack_one(const BatchEntry& entry, const BatchOptions& options, EntryResult* result) {
    result->dependencies = input_dependencies(entry.input);
    std::error_code ec;
    const auto size = fs::file_size(entry.input, ec);
    result->input_bytes = ec ? 0 : std::uint64_t(size);
    std::vector<std::string> hashes;
    for (const std::string& d : result->dependencies) hashes.push_back(sha256_file(d));
    PackOptions pack_options = entry.options;
    pack_options.threads = 0;  // the batch's arena decides
    pack_options.metadata = pack_metadata(hashes, pack_options);
    if (options.update &&
        is_up_to_date(entry.output, result->dependencies, build_key(hashes, pack_options))) {
        result->status = EntryStatus::up_to_date;
        return;
    }
    if (options.create_directories) {
        const fs::path parent = fs::path(entry.output).parent_path();
        if (!parent.empty()) fs::create_directories(parent, ec);
    }
    result->summary = pack_file(entry.input, entry.output, pack_options);
    result->status = EntryStatus::packed;
}

/// Marks entries whose outputs coincide, or whose output is another entry's input, as failed
/// (before anything runs, so the outcome does not depend on which would have finished first).
void reject_collisions(const std::vector<BatchEntry>& entries, BatchResult* result) {
    std::map<std::string, std::vector<std::size_t>> by_output;
    std::map<std::string, std::size_t> by_input;
    const auto key = [](const std::string& p) {
        std::error_code ec;
        const fs::path abs = fs::absolute(p, ec);
        return (ec ? fs::path(p) : abs).lexically_normal().string();
    };
    for (std::size_t i = 0; i < entries.size(); ++i) {
        by_output[key(entries[i].output)].push_back(i);
        by_input.emplace(key(entries[i].input), i);
    }
    for (const auto& [out, users] : by_output) {
        if (users.size() > 1) {
            std::set<std::string> inputs;
            for (std::size_t i : users) inputs.insert(entries[i].input);
            std::string list;
            for (const std::string& in : inputs) list += (list.empty() ? "'" : ", '") + in + "'";
            for (std::size_t i : users)
                result->entries[i].message = "output '" + entries[i].output +
                                             "' would be written by several inputs: " + list;
        }
        if (const auto it = by_input.find(out); it != by_input.end() && users.size() == 1) {
            const std::size_t i = users.front();
            if (it->second != i)
                result->entries[i].message =
                    "output '" + entries[i].output + "' is the input of another entry";
        }
    }
}

}  // namespace

BatchResult run_batch(const std::vector<BatchEntry>& entries, const BatchOptions& options,
                      BatchObserver* observer) {
    BatchResult result;
    result.entries.resize(entries.size());
    reject_collisions(entries, &result);

    std::uint64_t total_bytes = 0;
    for (const BatchEntry& e : entries) {
        std::error_code ec;
        const auto size = fs::file_size(e.input, ec);
        if (!ec) total_bytes += std::uint64_t(size);
    }
    std::mutex report_mutex;
    if (observer) observer->started(entries.size(), total_bytes);

    const int threads =
        options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
    tbb::task_arena arena(threads);
    MemoryGate gate(options.memory_budget ? options.memory_budget : default_memory_budget());
    std::atomic<std::size_t> next{0};
    const auto worker = [&] {
        for (;;) {
            const std::size_t i = next.fetch_add(1);
            if (i >= entries.size()) return;
            EntryResult& r = result.entries[i];
            if (r.message.empty()) {
                const std::uint64_t granted = gate.acquire(estimate_working_set(entries[i].input));
                try {
                    arena.execute([&] {
                        tbb::this_task_arena::isolate([&] { pack_one(entries[i], options, &r); });
                    });
                } catch (const std::exception& e) {
                    r.status = EntryStatus::failed;
                    r.message = e.what();
                }
                gate.release(granted);
            }
            if (!r.message.empty()) r.status = EntryStatus::failed;
            std::lock_guard<std::mutex> lock(report_mutex);
            if (r.status == EntryStatus::packed) ++result.packed;
            else if (r.status == EntryStatus::up_to_date) ++result.up_to_date;
            else ++result.failed;
            if (observer) observer->finished(entries[i], r);
        }
    };
    const std::size_t jobs = std::min<std::size_t>(
        entries.size(), std::size_t(options.jobs > 0 ? options.jobs : threads));
    std::vector<std::thread> pool;
    for (std::size_t k = 1; k < jobs; ++k) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    return result;
}

bool output_is_directory(const std::vector<std::string>& inputs, const std::string& output) {
    std::error_code ec;
    return inputs.size() > 1 || (!output.empty() && output.back() == '/') ||
           fs::is_directory(output, ec);
}

std::string output_in_directory(const std::string& input, const std::string& directory) {
    return (fs::path(directory) / fs::path(input).stem()).string() + ".areal";
}

std::vector<BatchEntry> entries_for_inputs(const std::vector<std::string>& inputs,
                                           const std::string& output, const PackOptions& options) {
    if (inputs.empty()) throw PackError("no input given");
    const bool directory = output_is_directory(inputs, output);
    std::vector<BatchEntry> entries;
    for (const std::string& in : inputs)
        entries.push_back({in, directory ? output_in_directory(in, output) : output, options});
    return entries;
}

namespace {

using json = nlohmann::json;

void apply_options(const json& object, const std::string& where, PackOptions* options,
                   bool allow_paths) {
    if (!object.is_object()) throw PackError(where + ": expected an object");
    for (const auto& [key, value] : object.items()) {
        if (key == "colorspace") {
            if (!value.is_string()) throw PackError(where + ": 'colorspace' must be a string");
            try {
                options->color_space = parse_color_space(value.get<std::string>());
            } catch (const PackError& e) {
                throw PackError(where + ": " + e.what());
            }
        } else if (key == "payload") {
            if (!value.is_string() ||
                (value.get<std::string>() != "blocked" && value.get<std::string>() != "exact64"))
                throw PackError(where + ": 'payload' must be \"blocked\" or \"exact64\"");
            options->payload = value.get<std::string>() == "blocked" ? RasterPayloadChoice::blocked
                                                                     : RasterPayloadChoice::exact64;
        } else if (key == "max_output_gib") {
            if (!value.is_number() || !(value.get<double>() >= 1.0 / 1024) ||
                !(value.get<double>() <= 1024.0 * 1024))
                throw PackError(where + ": 'max_output_gib' must be a number in [1/1024, 2^20]");
            options->max_output_bytes =
                std::uint64_t(value.get<double>() * double(std::uint64_t(1) << 30));
        } else if (!(allow_paths && (key == "input" || key == "output"))) {
            throw PackError(where + ": unknown key '" + key + "'");
        }
    }
}

}  // namespace

std::vector<BatchEntry> entries_from_manifest(const std::string& path,
                                              const std::string& output_directory,
                                              const PackOptions& defaults) {
    std::ifstream in(path);
    if (!in) throw PackError("cannot open manifest '" + path + "'");
    json doc;
    try {
        doc = json::parse(in);
    } catch (const json::exception& e) {
        throw PackError("manifest '" + path + "': " + e.what());
    }
    PackOptions base = defaults;
    const json* list = &doc;
    if (doc.is_object()) {
        for (const auto& [key, value] : doc.items())
            if (key != "defaults" && key != "textures")
                throw PackError("manifest '" + path + "': unknown key '" + key +
                                "' (expected 'defaults' and 'textures')");
        if (doc.contains("defaults"))
            apply_options(doc["defaults"], "manifest '" + path + "': defaults", &base, false);
        if (!doc.contains("textures"))
            throw PackError("manifest '" + path + "': no 'textures' array");
        list = &doc["textures"];
    }
    if (!list->is_array())
        throw PackError("manifest '" + path + "': 'textures' must be an array of entries");
    const fs::path dir = fs::path(path).parent_path();
    const auto resolve = [&dir](const std::string& p) {
        return fs::path(p).is_absolute() || dir.empty() ? p : (dir / p).string();
    };
    std::vector<BatchEntry> entries;
    for (std::size_t i = 0; i < list->size(); ++i) {
        const json& item = (*list)[i];
        const std::string where = "manifest '" + path + "': textures[" + std::to_string(i) + "]";
        BatchEntry e{"", "", base};
        apply_options(item, where, &e.options, true);
        if (!item.contains("input") || !item["input"].is_string() ||
            item["input"].get<std::string>().empty())
            throw PackError(where + ": 'input' (a non-empty string) is required");
        e.input = resolve(item["input"].get<std::string>());
        if (item.contains("output")) {
            if (!item["output"].is_string() || item["output"].get<std::string>().empty())
                throw PackError(where + ": 'output' must be a non-empty string");
            e.output = resolve(item["output"].get<std::string>());
        } else {
            e.output = output_in_directory(e.input, output_directory.empty()
                                                        ? (dir.empty() ? "." : dir.string())
                                                        : output_directory);
        }
        entries.push_back(std::move(e));
    }
    return entries;
}

std::vector<std::string> input_dependencies(const std::string& input) { return {input}; }

namespace {

std::string make_escape(const std::string& path) {
    std::string s;
    for (char c : path) {
        if (c == ' ' || c == '#') s += '\\';
        if (c == '$') s += '$';
        s += c;
    }
    return s;
}

}  // namespace

std::string depfile_text(const std::vector<BatchEntry>& entries, const BatchResult& result) {
    std::string text;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        if (result.entries[i].status == EntryStatus::failed) continue;
        text += make_escape(entries[i].output) + ":";
        for (const std::string& d : result.entries[i].dependencies) text += " " + make_escape(d);
        text += "\n";
    }
    return text;
}

void write_text_file_atomic(const std::string& path, const std::string& text) {
    const std::string temporary = path + ".tmp" + std::to_string(::getpid());
    if (const fs::path parent = fs::path(path).parent_path(); !parent.empty()) {
        std::error_code ec;
        fs::create_directories(parent, ec);  // a failure shows as the open's error below
    }
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text;
        out.flush();
        if (!out) {
            std::error_code ec;
            fs::remove(temporary, ec);
            throw PackError("cannot write '" + path + "'");
        }
    }
    std::error_code ec;
    fs::rename(temporary, path, ec);
    if (ec) {
        fs::remove(temporary, ec);
        throw PackError("cannot write '" + path + "': " + ec.message());
    }
}

std::string batch_summary(const BatchResult& r) {
    const std::size_t n = r.entries.size();
    return std::to_string(n) + " file" + (n == 1 ? "" : "s") + ": " + std::to_string(r.packed) +
           " packed, " + std::to_string(r.up_to_date) + " up to date, " + std::to_string(r.failed) +
           " failed";
}

}  // namespace areal::packer
