// areal-pack: parses arguments, calls the packer library, reports. Errors: one line on
// stderr, "areal-pack: error: ...", exit 1 (2 for usage errors).
#include <areal/areal.hpp>
#include <areal/format/temporary_files.hpp>
#include <areal/packer/inspect.hpp>
#include <areal/packer/pack.hpp>
#include <areal/packer/render.hpp>
#include "pack_command.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

namespace {

int fail(const std::string& message, int code) {
    std::string line = message;
    for (char& ch : line)
        if (ch == '\n' || ch == '\r') ch = ' ';
    std::cerr << "areal-pack: error: " << line << "\n";
    return code;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace areal::packer;
    // A run interrupted by a signal leaves neither a partial output (rename) nor its
    // temporary file (SPEC.md 4).
    areal::format::remove_temporary_files_on_signal();
    CLI::App app{"areal-pack: packs images into areal textures (exact area-integral filtering)"};
    app.set_version_flag("--version", std::string("areal-pack ") + version_string());
    app.require_subcommand(1);

    std::string input, output, colour = "auto", size;
    int threads = 0;
    double max_output_gib = 4.0;
    double max_memory_gib = 0;  // 0: the memory available when the job starts
    bool exr_float = false;

    CLI::App* pack = app.add_subcommand("pack", "pack an image (PNG, JPEG, TIFF, OpenEXR, ...)");
    PackCommand pack_command;  // the multi-input, manifest, update and depfile options
    pack->add_option("INPUT", pack_command.inputs, "source images");
    pack->add_option("-o,--output", pack_command.output,
                     "packed texture to write; a directory for several inputs (or with a "
                     "trailing '/'): DIR/<input stem>.areal");
    pack->add_option("--manifest", pack_command.manifest,
                     "JSON manifest of textures: {\"defaults\": {...}, \"textures\": [{\"input\", "
                     "\"output\", \"colorspace\", \"max_output_gib\"}, ...]}")
        ->check(CLI::ExistingFile);
    pack->add_flag("-u,--update", pack_command.batch.update,
                   "skip outputs newer than their inputs and made with the same options and "
                   "packer version (the build key in the file's META section)");
    pack->add_option("--depfile", pack_command.depfile,
                     "write a Make/Ninja depfile: each output and the files it depends on");
    pack->add_flag("-q,--quiet", pack_command.quiet, "print errors only");
    pack->add_option("--progress", pack_command.progress,
                     "progress on stderr: auto (a bar on a terminal, after a second), always, "
                     "never")
        ->check(CLI::IsMember({"auto", "always", "never"}));
    pack->add_option("--jobs", pack_command.batch.jobs,
                     "files packed at once (0: as many as threads); memory is bounded anyway")
        ->check(CLI::Range(0, 1024));
    pack->add_option("--colorspace", colour,
                     "how colour samples are encoded: auto (OIIO's colour-space tag, else "
                     "integer = sRGB, float = linear), srgb or linear")
        ->check(CLI::IsMember({"auto", "srgb", "linear"}, CLI::ignore_case));
    pack->add_option("--threads", threads, "worker threads (0: all cores); output is identical")
        ->check(CLI::Range(0, 1024));
    pack->add_option("--max-output-gib", max_output_gib,
                     "refuse to write a packed file larger than this (GiB, default 4)")
        ->check(CLI::Range(1.0 / 1024, 1024.0 * 1024));  // converted to bytes: keep it finite

    const char* memory_help =
        "refuse, before allocating, a job needing more memory than this (GiB; default: the "
        "memory available now, from /proc/meminfo and the cgroup limit)";
    pack->add_option("--max-memory", max_memory_gib, memory_help)
        ->check(CLI::Range(1.0 / 1024, 1024.0 * 1024));

    std::string payload = "blocked";
    pack->add_option("--payload", payload,
                     "raster payload: blocked (default; RBLK, texels on a 2^-16 grid, ~3 bytes "
                     "per texel and channel) or exact64 (RSAT, the exact 64-bit table, 8 bytes)")
        ->check(CLI::IsMember({"blocked", "exact64"}));
    int max_level = -1;
    pack->add_option("--max-level", max_level,
                     "the finest tree level kept (1..24): squares of 2^-N of the texture; "
                     "default: from --finest-footprint, else 16 (SVG) or the image's own depth "
                     "(raster: never finer; a coarser level keeps min(side, 2^N) texels per "
                     "side, each the exact box average of the source over its square)")
        ->check(CLI::Range(1, 24));
    double finest_footprint = 0;
    pack->add_option("--finest-footprint", finest_footprint,
                     "the texture-plane width of the smallest pixel footprint the scene will "
                     "produce, in unit-texture units (areal-view prints it): no level finer "
                     "than it is kept: level ceil(log2(1/X)) for SVG, one finer for raster "
                     "(texels at most X/2 wide, each the exact box average of the source)")
        ->check(CLI::Range(1e-9, 1.0));
    bool strict = false;
    pack->add_flag("--strict", strict,
                   "SVG inputs: unsupported content (text, filters, masks, ...) is an error, "
                   "not a warning");
    std::uint64_t svg_max_points = 0;  // 0: the SVG parser's default, 2^21
    pack->add_option("--max-svg-points", svg_max_points,
                     "SVG inputs: most flattened points in the whole document (default "
                     "2097152 = 2^21, a bound for untrusted files; packing costs about 1.2 KB "
                     "of memory and 10 us of CPU per point, ~2.6 GB and ~25 s at the default)")
        ->check(CLI::Range(std::uint64_t(1), std::uint64_t(1) << 30));
    bool sync = false;
    pack->add_flag("--sync", sync,
                   "fsync the output before renaming it into place, so it survives a power "
                   "loss (slower; without it the write is still atomic for a failed or killed "
                   "run, as with make-style tools)");

    CLI::App* info = app.add_subcommand("info", "describe a packed texture");
    info->add_option("FILE", input, "packed texture")->required();

    CLI::App* render = app.add_subcommand(
        "render", "render a packed texture as an image, each pixel the exact mean over its square");
    render->add_option("FILE", input, "packed texture")->required();
    render->add_option("-o,--output", output, "image to write (.png: 8-bit sRGB; .exr: linear)")
        ->required();
    render->add_option("--size", size,
                       "output size WxH, e.g. 512x512 (default: the source's own size, an SVG's "
                       "width x height)");
    render->add_flag("--float", exr_float, "EXR: write 32-bit float instead of half");
    render->add_option("--threads", threads, "worker threads (0: all cores); output is identical")
        ->check(CLI::Range(0, 1024));
    render->add_option("--max-memory", max_memory_gib, memory_help)
        ->check(CLI::Range(1.0 / 1024, 1024.0 * 1024));

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return fail(std::string(e.what()) + " (run 'areal-pack --help')", 2);
    }

    try {
        if (*pack) {
            PackOptions options;
            options.color_space = parse_color_space(colour);
            options.threads = threads;
            options.sync = sync;
            options.max_level = max_level;
            options.finest_footprint = finest_footprint;
            options.strict = strict;
            options.svg_max_points = svg_max_points;
            options.payload =
                payload == "exact64" ? RasterPayloadChoice::exact64 : RasterPayloadChoice::blocked;
            options.max_output_bytes =
                std::uint64_t(max_output_gib * double(std::uint64_t(1) << 30));
            options.max_memory_bytes =
                std::uint64_t(max_memory_gib * double(std::uint64_t(1) << 30));
            pack_command.options = options;
            pack_command.batch.threads = threads;
            return run_pack_command(pack_command);
        } else if (*info) {
            std::cout << describe_file(input);
        } else if (*render) {
            RenderOptions options;
            if (size.empty()) {
                // The source's own size (INFO): the SVG's width x height, a raster's pixels.
                areal::Error err;
                const auto texture = areal::Texture::open(input, &err);
                if (!texture) throw PackError("cannot open '" + input + "': " + err.message);
                options.width = int(texture->info().source_width);
                options.height = int(texture->info().source_height);
            } else {
                try {
                    parse_size(size, &options);
                } catch (const PackError& e) {
                    return fail(e.what(), 2);
                }
            }
            options.exr_float = exr_float;
            options.threads = threads;
            options.max_memory_bytes =
                std::uint64_t(max_memory_gib * double(std::uint64_t(1) << 30));
            render_file(input, output, options);
            std::cout << "rendered " << input << " -> " << output << " (" << options.width << "x"
                      << options.height << ")\n";
        }
    } catch (const std::exception& e) {
        return fail(e.what(), 1);
    }
    return 0;
}
