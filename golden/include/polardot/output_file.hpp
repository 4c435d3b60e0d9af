// OutputFile: write to a temporary file beside the target and rename it into
// place on commit(), so an error or a kill never leaves a truncated file
// under the requested name.  "-" means standard output.
#pragma once

#include <fstream>
#include <ostream>
#include <string>

namespace polardot {

class OutputFile {
public:
    // Throws std::runtime_error when the temporary file cannot be created.
    explicit OutputFile(const std::string& path);
    ~OutputFile();  // removes the temporary file unless committed

    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    std::ostream& stream();
    // Flush, close and rename into place; throws std::runtime_error on failure.
    void commit();
    const std::string& path() const { return path_; }
    bool is_stdout() const { return path_ == "-"; }

private:
    std::string path_;
    std::string temp_path_;
    std::ofstream file_;
    bool committed_ = false;
};

// Throws std::runtime_error when path names a directory (a rename onto it
// would fail only after the work was done).
void check_writable_target(const std::string& path);

// The temporary name OutputFile would use for path (for other writers, such
// as a VCD dumper, that open their own file).
std::string temporary_name_for(const std::string& path);
// Temporary files to remove if SIGINT or SIGTERM ends the process.
void track_temporary(const std::string& temp);
void untrack_temporary(const std::string& temp);
// Rename temp into place; throws std::runtime_error naming the target.
void rename_into_place(const std::string& temp, const std::string& path);

}  // namespace polardot
