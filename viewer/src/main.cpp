// areal-view placeholder: prints its usage and that the viewer is not implemented yet.
// `--version` reports the versions of the libraries it links (Embree, GLFW, Draco), creating
// and releasing an Embree device so that a broken installation shows up here and not later.
#include <GLFW/glfw3.h>
#include <draco/core/draco_version.h>
#include <embree3/rtcore.h>

#include <cstdio>
#include <cstring>

namespace {

constexpr int EXIT_USAGE = 2;

void print_usage(std::FILE* out) {
    std::fprintf(out,
                 "usage: areal-view SCENE [options]\n"
                 "       areal-view --version\n"
                 "\n"
                 "Ray traces a scene with Embree and filters its textures by exact area\n"
                 "integration (libareal). The viewer is not implemented yet.\n");
}

int print_version() {
    // Embree: the library's own version, from a live device (RTC_VERSION is the header's).
    RTCDevice device = rtcNewDevice("threads=1");
    if (device == nullptr) {
        std::fprintf(stderr, "areal-view: error: Embree could not create a device (code %d)\n",
                     int(rtcGetDeviceError(nullptr)));
        return 1;
    }
    const long long embree = rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_VERSION);
    rtcReleaseDevice(device);
    std::printf("areal-view 0.1.0 (placeholder)\n");
    std::printf("  Embree %lld.%lld.%lld\n", embree / 10000, (embree / 100) % 100, embree % 100);
    std::printf("  GLFW %s\n", glfwGetVersionString());
    std::printf("  Draco %s\n", draco::kDracoVersion);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 2 && std::strcmp(argv[1], "--version") == 0) return print_version();
    if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
        print_usage(stdout);
        return 0;
    }
    print_usage(stderr);
    std::fprintf(stderr, "areal-view: error: the viewer is not implemented yet\n");
    return EXIT_USAGE;
}
