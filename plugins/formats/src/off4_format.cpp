#include "off4_format.h"

#include "messages.h"
#include "off4_reader.h"
#include "progress.h"

namespace fourveo::formats {

sdk::FileFormat off4Format() {
    return {"4off",
            message(QT_TRANSLATE_NOOP("fourveo::formats", "4OFF polytope (Stella4D, miratope)")),
            {"off", "4off"},
            sdk::MeshKind::Tet4};
}

bool Off4Importer::read(const std::string &path, const sdk::ResolvedParameters &,
                        sdk::MeshData &out, const sdk::ProgressCallback &progress,
                        std::string *error) const {
    if (!reportProgress(progress, 0.0, path, error))
        return false;
    const std::function<bool(double)> scaled = [&progress](double fraction) {
        return !progress || progress(0.2 + 0.8 * fraction);
    };
    TetMesh4 mesh;
    if (!importOff4File(path, mesh, error, scaled))
        return false;
    out = std::move(mesh);
    finishProgress(progress);
    return true;
}

} // namespace fourveo::formats
