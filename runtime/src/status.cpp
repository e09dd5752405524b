// Names of status codes.
#include <areal/areal.hpp>

namespace areal {

const char* status_name(Status status) noexcept {
    switch (status) {
        case Status::ok: return "ok";
        case Status::invalid_argument: return "invalid_argument";
        case Status::io_error: return "io_error";
        case Status::format_error: return "format_error";
        case Status::unsupported: return "unsupported";
        case Status::out_of_memory: return "out_of_memory";
        case Status::internal_error: return "internal_error";
    }
    return "unknown_status";
}

}  // namespace areal
