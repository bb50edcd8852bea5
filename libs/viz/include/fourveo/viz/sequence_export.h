#pragma once
// Exporting a scene's frames as an OBJ sequence (DIR/name.####.obj plus one shared .mtl), the
// engine behind `fourveo-cli export` and the studio's export dialog.
//
// Frames are computed by `jobs` worker threads and committed by the calling thread in frame
// order, in batches (group commit): a worker writes FILE.tmp without flushing it; the caller
// flushes the file system once for every frame that is ready, then renames each into place and
// reports it. A file under its final name is therefore always complete and on disk, and one flush
// serves many frames, so the workers never wait for the disk. The files are the same for any
// number of jobs: each frame is a function of the scene alone.
#include <fourveo/viz/frame_geometry.h>
#include <fourveo/viz/sequence_path.h>

#include <fourveo/mesh/obj.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace fourveo::doc {
class Scene;
}

namespace fourveo::viz {

struct SequenceExportSettings {
    SequencePattern pattern;
    std::vector<double> frames; ///< in the order they are written and reported (sub-frames too)
    FrameGeometryOptions geometry;
    ObjWriteOptions write;
    int jobs = 1;              ///< frames computed at once
    bool skipExisting = false; ///< leave frames whose file exists alone
    std::string program;       ///< first header line, e.g. "Fourveo 0.1.0 (fourveo-cli export)"
    std::string source;        ///< the scene's file name, for the header
    /// Frames whose colours go into the .mtl besides `frames` (the scene's whole range, so every
    /// farm task of one sequence writes the same library).
    std::vector<double> materialFrames;
};

struct FrameReport {
    enum class Outcome { Saved, Skipped, Failed };
    std::size_t index = 0; ///< position in SequenceExportSettings::frames
    double frame = 0.0;
    Outcome outcome = Outcome::Saved;
    std::string path;  ///< the frame's file
    std::string error; ///< why a failed frame failed
};

struct SequenceExportCallbacks {
    /// Called on the calling thread, once per frame, in frame order, as soon as the frame and
    /// every one before it are done.
    std::function<void(const FrameReport &)> frameDone;
    /// Polled by the workers and the caller: when it turns true, no new frame is started, the
    /// frames in progress are finished and committed, and exportSequence() returns.
    std::function<bool()> stopRequested;
};

struct SequenceExportResult {
    std::size_t written = 0;
    std::size_t skipped = 0;
    std::size_t failed = 0;
    bool stopped = false; ///< stopRequested() ended the export early
    /// Nothing was written: the folder could not be made, or a frame's geometry holds a number
    /// no float holds (the message names the frame, the object and the value; frame_range.h).
    std::string setupError;
    std::string libraryError; ///< the .mtl could not be written (the frames still were)

    bool complete(std::size_t frames) const {
        return setupError.empty() && libraryError.empty() && !stopped && failed == 0 &&
               written + skipped == frames;
    }
};

/// Writes the sequence. Never throws for a frame: a frame that fails is reported and the others
/// are still written.
SequenceExportResult exportSequence(const doc::Scene &scene, const SequenceExportSettings &settings,
                                    const SequenceExportCallbacks &callbacks = {});

} // namespace fourveo::viz
