#pragma once
// File names of a frame sequence: DIR/name.####.obj, where the run of '#' in the file name is the
// frame number, zero-padded to the run's length and growing past it (name.12345.obj). Negative
// frames keep their sign inside the width, as printf's %04d and Blender write them: frame -1 with
// #### is name.-001.obj.
#include <string>

namespace fourveo::viz {

class SequencePattern {
public:
    /// Splits `pattern` at the run of '#' in its file name (the part after the last '/'). More
    /// than one run is an error; no '#' at all gives a pattern for a single file. Returns false
    /// with a message on error.
    static bool parse(const std::string &pattern, SequencePattern &out, std::string *error);

    /// False when the pattern has no '#': it names one file, whatever the frame.
    bool hasFrameNumber() const { return m_width > 0; }
    /// A sub-frame adds its fraction in three decimals after the padded whole part:
    /// name.0012.250.obj for 12.25. A whole frame keeps its name (name.0012.obj), or with
    /// `decimals` gets them too (name.0012.000.obj): a sequence with sub-frames names all its
    /// frames so, and its files sort by time.
    std::string path(double frame, bool decimals = false) const;
    /// The material library beside the frames: the file name without its frame number and
    /// extension, e.g. DIR/name.####.obj → DIR/name.mtl ("materials.mtl" when nothing is left).
    std::string materialLibraryPath() const;
    /// The same without the folder, as `mtllib` refers to it.
    std::string materialLibraryName() const;
    /// The folder part, with its trailing '/' ("" for the current folder).
    const std::string &folder() const { return m_folder; }

private:
    std::string m_folder; ///< up to and including the last '/'
    std::string m_prefix; ///< file name before the '#' run
    std::string m_suffix; ///< file name after it
    int m_width = 0;
};

} // namespace fourveo::viz
