// The batch reporter (packer/include/areal/packer/progress.hpp).
#include <areal/packer/progress.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>

#include <sys/ioctl.h>
#include <unistd.h>

namespace areal::packer {

ProgressMode parse_progress_mode(const std::string& text) {
    if (text == "never") return ProgressMode::never;
    if (text == "auto") return ProgressMode::automatic;
    if (text == "always") return ProgressMode::always;
    throw PackError("unknown progress mode '" + text + "' (expected never, auto or always)");
}

namespace {

/// "512 B", "3.4 KiB", "12.0 MiB", "1.5 GiB".
std::string human_bytes(double bytes) {
    char buf[32];
    if (bytes < 1024) {
        std::snprintf(buf, sizeof buf, "%.0f B", bytes);
        return buf;
    }
    const char* units[] = {"KiB", "MiB", "GiB", "TiB"};
    int u = 0;
    bytes /= 1024;
    while (bytes >= 1024 && u < 3) bytes /= 1024, ++u;
    std::snprintf(buf, sizeof buf, "%.1f %s", bytes, units[u]);
    return buf;
}

std::string clock_text(double seconds) {
    const long long s = (long long)std::llround(std::max(0.0, seconds));
    char buf[32];
    if (s >= 3600)
        std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
    else std::snprintf(buf, sizeof buf, "%lld:%02lld", s / 60, s % 60);
    return buf;
}

int terminal_width(int fd) {
    struct winsize ws {};
    if (::ioctl(fd, TIOCGWINSZ, &ws) == 0 && ws.ws_col >= 20) return ws.ws_col;
    return 80;
}

}  // namespace

std::string progress_text(std::size_t files_done, std::size_t files, std::uint64_t bytes_done,
                          std::uint64_t bytes, double seconds) {
    std::string s = std::to_string(files_done) + "/" + std::to_string(files) + " files, " +
                    human_bytes(double(bytes_done)) + " of " + human_bytes(double(bytes)) + ", ";
    const double rate = seconds > 0 ? double(bytes_done) / seconds : 0.0;
    s += human_bytes(rate) + "/s, ETA ";
    if (bytes_done == 0 || rate <= 0) return s + "?";
    return s + clock_text(double(bytes - std::min(bytes, bytes_done)) / rate);
}

std::string progress_bar(double fraction, int width) {
    if (!(fraction >= 0)) fraction = 0;
    fraction = std::min(fraction, 1.0);
    const int inner = std::max(width - 2, 1);
    const int filled = int(std::floor(fraction * inner));
    return "[" + std::string(std::size_t(filled), '#') +
           std::string(std::size_t(inner - filled), '.') + "]";
}

BatchReporter::BatchReporter(ProgressMode mode, int err_fd, std::FILE* out, Clock clock)
    : m_mode(mode), m_err_fd(err_fd), m_out(out), m_clock(std::move(clock)) {
    if (!m_clock) {
        const auto start = std::chrono::steady_clock::now();
        m_clock = [start] {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        };
    }
    m_terminal = ::isatty(err_fd) == 1;
}

void BatchReporter::write_err(const std::string& text) const {
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t w = ::write(m_err_fd, text.data() + done, text.size() - done);
        if (w <= 0) return;  // a closed stderr loses progress, never the run
        done += std::size_t(w);
    }
}

void BatchReporter::started(std::size_t files, std::uint64_t input_bytes) {
    m_files = files;
    m_bytes = input_bytes;
    if (m_mode == ProgressMode::always) draw(false);
}

void BatchReporter::finished(const BatchEntry& entry, const EntryResult& result) {
    ++m_done;
    m_bytes_done += result.input_bytes;
    const bool has_line = result.status == EntryStatus::failed || m_out != nullptr;
    // A per-file line goes out with the bar cleared, so the two never share a terminal line.
    const bool redraw = has_line && m_bar_visible;
    if (redraw) {
        write_err("\r\033[K");
        m_bar_visible = false;
    }
    if (result.status == EntryStatus::failed) {
        std::string line = result.message;
        for (char& ch : line)
            if (ch == '\n' || ch == '\r') ch = ' ';
        write_err("areal-pack: error: " + line + "\n");
    } else if (m_out) {
        if (result.status == EntryStatus::packed)
            std::fprintf(m_out, "%s\n", format_summary(result.summary, entry.output).c_str());
        else std::fprintf(m_out, "up to date: %s\n", entry.output.c_str());
        std::fflush(m_out);
    }
    draw(redraw);
}

void BatchReporter::draw(bool force) {
    if (m_mode == ProgressMode::never) return;
    if (!m_terminal && m_mode != ProgressMode::always) return;
    const double now = m_clock();
    if (m_mode == ProgressMode::automatic && now < 1.0) return;
    const bool last = m_done == m_files;
    if (m_terminal) {
        // At most 10 redraws a second: a thousand tiny files must not flood the terminal.
        if (!force && !last && now - m_last_draw < 0.1) return;
        const std::string text = progress_text(m_done, m_files, m_bytes_done, m_bytes, now);
        const int width = terminal_width(m_err_fd);
        const int bar = std::max(10, std::min(40, width - int(text.size()) - 2));
        std::string line =
            progress_bar(m_files ? double(m_done) / double(m_files) : 1.0, bar) + " " + text;
        if (int(line.size()) > width - 1) line.resize(std::size_t(width - 1));
        write_err("\r" + line + "\033[K");
        m_bar_visible = true;
    } else {
        if (!last && now - m_last_draw < 1.0) return;
        write_err("progress: " + progress_text(m_done, m_files, m_bytes_done, m_bytes, now) + "\n");
    }
    m_last_draw = now;
}

void BatchReporter::close() {
    if (m_bar_visible) write_err("\n");
    m_bar_visible = false;
}

}  // namespace areal::packer
