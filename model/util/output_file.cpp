// OutputFile: atomic replacement of regular files, direct writes to devices and FIFOs, symlinks
// followed, "-" as stdout; a fixed-size registry of live temporary files for signal handlers.
#include "model/util/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <random>
#include <system_error>
#include <vector>

#include "model/util/text_limits.h"

namespace heavelab {
namespace {

namespace fs = std::filesystem;

std::string quoted(const fs::path& p) {
    return "'" + shortenForMessage(p.string()) + "'";
}

[[noreturn]] void fail(const fs::path& p, const std::string& why) {
    throw OutputError("cannot write " + quoted(p) + ": " + why);
}

// Registry of live temporary paths. Plain arrays and atomics only, so the signal handler can
// walk it: a slot is 0 free, 1 being filled, 2 live (only live slots are unlinked).
constexpr int kSlots = 64;
constexpr std::size_t kPathMax = 4096;
std::atomic<int> slotState[kSlots];
char slotPath[kSlots][kPathMax];

int registerTemp(const fs::path& p) {
    const std::string& s = p.native();
    if (s.size() >= kPathMax) return -1;  // not removable on interrupt; still removed on unwind
    for (int i = 0; i < kSlots; ++i) {
        int expected = 0;
        if (slotState[i].compare_exchange_strong(expected, 1)) {
            std::memcpy(slotPath[i], s.c_str(), s.size() + 1);
            slotState[i].store(2);
            return i;
        }
    }
    return -1;
}

void unregisterTemp(int slot) {
    if (slot >= 0) slotState[slot].store(0);
}

// Follows symbolic links (at most 40, as the kernel does) to the path that finally names a file.
fs::path followLinks(const fs::path& target) {
    fs::path p = target;
    for (int hops = 0; hops < 40; ++hops) {
        std::error_code ec;
        if (!fs::is_symlink(fs::symlink_status(p, ec))) return p;
        fs::path next = fs::read_symlink(p, ec);
        if (ec) fail(target, ec.message());
        p = next.is_absolute() ? next : p.parent_path() / next;
    }
    fail(target, "too many levels of symbolic links");
}

// Creates a new, empty, uniquely named file next to the target (O_EXCL: never an existing one).
// The name is registered before the file exists, so an interrupt in between leaves nothing.
fs::path createTempNextTo(const fs::path& resolved, mode_t mode, int& slot) {
    std::random_device rd;
    std::mt19937_64 gen((static_cast<std::uint64_t>(rd()) << 32) ^ rd() ^
                        static_cast<std::uint64_t>(::getpid()));
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string name = ".";  // appended, not operator+: GCC 12 warns falsely (-Wrestrict)
        name.append(resolved.filename().string()).append(".tmp");
        name.append(std::to_string(gen() % 1000000000u));
        const fs::path tmp = resolved.parent_path() / name;
        slot = registerTemp(tmp);
        const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
        if (fd >= 0) {
            ::close(fd);
            return tmp;
        }
        const int err = errno;
        unregisterTemp(slot);  // not ours (EEXIST) or not created
        slot = -1;
        if (err != EEXIST) fail(resolved, std::strerror(err));
    }
    fail(resolved, "cannot create a temporary file");
}

}  // namespace

// Writes go straight to the descriptor through a 64 kB buffer; the first failing write's errno
// is kept, so a full disk is reported as such at commit, whichever write hit it.
class OutputFile::FdBuffer : public std::streambuf {
  public:
    explicit FdBuffer(int fd) : fd_(fd), data_(kSize) { setp(data_.data(), data_.data() + kSize); }
    ~FdBuffer() override { closeFd(); }
    FdBuffer(const FdBuffer&) = delete;
    FdBuffer& operator=(const FdBuffer&) = delete;

    int error() const { return error_; }
    // Flushes and closes; false (error() says why) if a write or the close failed.
    bool finish() {
        const bool flushed = drain();
        const bool closed = closeFd();
        return flushed && closed && error_ == 0;
    }

  protected:
    int_type overflow(int_type c) override {
        if (!drain()) return traits_type::eof();
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    int sync() override { return drain() ? 0 : -1; }

  private:
    static constexpr std::size_t kSize = 1 << 16;
    bool drain() {
        const char* p = pbase();
        while (p < pptr() && error_ == 0) {
            const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) error_ = errno;
            else p += n;
        }
        setp(data_.data(), data_.data() + kSize);
        return error_ == 0;
    }
    bool closeFd() {
        if (fd_ < 0) return true;
        const int rc = ::close(fd_);
        fd_ = -1;
        if (rc != 0 && error_ == 0 && errno != EINTR) error_ = errno;
        return rc == 0;
    }
    int fd_;
    int error_ = 0;
    std::vector<char> data_;
};

void OutputFile::open(const fs::path& p) {
    const int fd = ::open(p.c_str(), O_WRONLY | O_CLOEXEC | (mode_ == Mode::kAtomic ? O_TRUNC : 0));
    if (fd < 0) return;
    buffer_ = std::make_unique<FdBuffer>(fd);
    file_ = std::make_unique<std::ostream>(buffer_.get());
}

OutputFile::OutputFile(fs::path target) : target_(std::move(target)) {
    if (target_ == "-") {
        mode_ = Mode::kStdout;
        return;
    }
    if (target_.empty() || target_.filename().empty() || target_.filename() == "." ||
        target_.filename() == "..")
        fail(target_, "not a file name");
    // stat() follows links itself, so /dev/stdout -> /proc/self/fd/1 -> pipe:[…] is a FIFO here
    struct stat st {};
    const bool exists = ::stat(target_.c_str(), &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) fail(target_, "is a directory");
    if (exists && !S_ISREG(st.st_mode)) {
        // device, FIFO, socket: the name must stay what it is
        mode_ = Mode::kDirect;
        open(target_);
        if (!file_) fail(target_, std::strerror(errno));
        return;
    }
    resolved_ = followLinks(target_);  // the rename must replace the link's target, not the link
    mode_ = Mode::kAtomic;
    // a replaced file keeps its permissions; a new one gets 0666 minus the umask
    const mode_t mode = exists ? (st.st_mode & 07777) : 0666;
    temp_ = createTempNextTo(resolved_, mode, slot_);
    if (exists) ::chmod(temp_.c_str(), mode);  // open() applied the umask
    open(temp_);
    if (!file_) {
        const std::string why = std::strerror(errno);
        std::error_code ec;
        fs::remove(temp_, ec);
        unregisterTemp(slot_);
        fail(target_, why);
    }
}

OutputFile::~OutputFile() {
    if (mode_ != Mode::kAtomic || committed_) return;
    buffer_.reset();  // closes the descriptor
    ::unlink(temp_.c_str());  // best effort: nothing useful to do on failure
    unregisterTemp(slot_);
}

std::ostream& OutputFile::stream() {
    if (mode_ == Mode::kStdout) return std::cout;
    return *file_;
}

void OutputFile::commit() {
    if (committed_) return;
    if (mode_ == Mode::kStdout) {
        std::cout.flush();
        if (!std::cout) throw OutputError("cannot write to standard output");
        committed_ = true;
        return;
    }
    file_->flush();
    if (!buffer_->finish() || !file_->good())
        fail(target_, buffer_->error() != 0 ? std::strerror(buffer_->error())
                                            : std::string("the data could not be formatted"));
    if (mode_ == Mode::kAtomic) {
        if (::rename(temp_.c_str(), resolved_.c_str()) != 0) fail(target_, std::strerror(errno));
        unregisterTemp(slot_);
    }
    committed_ = true;
}

void writeFileAtomically(const fs::path& target, std::string_view data) {
    OutputFile f(target);
    f.stream().write(data.data(), static_cast<std::streamsize>(data.size()));
    f.commit();
}

fs::path resolveOutputPath(const fs::path& target) {
    if (target == "-") return target;
    std::error_code ec;
    fs::path p = followLinks(target);
    fs::path abs = fs::weakly_canonical(fs::absolute(p, ec), ec);
    if (ec) abs = fs::absolute(p, ec).lexically_normal();
    return abs;
}

bool sameFile(const fs::path& a, const fs::path& b) {
    if (a == "-" || b == "-") return a == b;
    if (resolveOutputPath(a) == resolveOutputPath(b)) return true;
    std::error_code ec;
    return fs::equivalent(a, b, ec) && !ec;
}

void removeLiveTempFiles() noexcept {
    for (int i = 0; i < kSlots; ++i)
        if (slotState[i].load() == 2) ::unlink(slotPath[i]);
}

int liveTempFileCount() noexcept {
    int n = 0;
    for (int i = 0; i < kSlots; ++i) n += slotState[i].load() == 2 ? 1 : 0;
    return n;
}

}  // namespace heavelab
