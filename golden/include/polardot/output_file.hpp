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

// The temporary name OutputFile would use for path (for other writers, such
// as a VCD dumper, that open their own file).
std::string temporary_name_for(const std::string& path);
// Rename temp into place; throws std::runtime_error naming the target.
void rename_into_place(const std::string& temp, const std::string& path);

}  // namespace polardot
