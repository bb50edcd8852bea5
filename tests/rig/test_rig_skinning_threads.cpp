// Skinning on the thread pool: the result does not depend on the thread count (bit for bit, each
// vertex is computed alone), and two callers skinning at once each get the single-threaded result.
#include <fourveo/math/rotor4.h>
#include <fourveo/math/transform.h>
#include <fourveo/rig/skinning.h>

#include <QTest>

#include <random>
#include <thread>

using namespace fourveo;
using namespace fourveo::rig;

namespace {

struct Scene {
    std::vector<Vec4> rest;
    SkinBinding binding;
    SkinningPalette palette;
};

Scene makeScene(std::size_t vertices) {
    Scene s;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    std::uniform_real_distribution<double> w(0.05, 1.0);
    std::uniform_int_distribution<JointIndex> joint(0, 15);
    std::normal_distribution<double> n;
    std::vector<std::vector<Influence>> lists(vertices);
    for (std::size_t v = 0; v < vertices; ++v) {
        s.rest.push_back(Vec4(u(rng), u(rng), u(rng), u(rng)));
        for (int k = 0; k < 4; ++k)
            lists[v].push_back({joint(rng), w(rng)});
    }
    SkinWeights weights;
    if (!buildSkinWeights(lists, 4, weights))
        qFatal("weights do not build");
    std::vector<Mat5> bind(16, Mat5::Identity()), world;
    for (int j = 0; j < 16; ++j)
        world.push_back(affineFromLinear(Rotor4(Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)),
                                                Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)))
                                             .toMatrix(),
                                         Vec4(u(rng), u(rng), u(rng), u(rng))));
    if (!bindSkin(weights, bind, vertices, {}, s.binding) ||
        !updateSkinningPalette(s.binding, world, s.palette))
        qFatal("binding fails");
    return s;
}

} // namespace

class RigSkinningThreadsTest : public QObject {
    Q_OBJECT
private slots:
    void skinning_isIdenticalForAnyThreadCount() {
        const Scene s = makeScene(100000);
        for (bool rotor : {false, true}) {
            std::vector<Vec4> one(s.rest.size()), two(s.rest.size()), all(s.rest.size());
            auto run = [&](std::vector<Vec4> &out, int threads) {
                return rotor ? skinRotorBlend(s.binding, s.palette, s.rest, out, threads)
                             : skinLinearBlend(s.binding, s.palette, s.rest, out, threads);
            };
            QVERIFY(run(one, 1));
            QVERIFY(run(two, 2));
            QVERIFY(run(all, 0));
            QVERIFY(one == two);
            QVERIFY(one == all);
        }
    }

    void concurrentCallers_eachGetTheSingleThreadedResult() {
        const Scene s = makeScene(60000);
        std::vector<Vec4> reference(s.rest.size());
        QVERIFY(skinRotorBlend(s.binding, s.palette, s.rest, reference, 1));
        std::vector<Vec4> a(s.rest.size()), b(s.rest.size());
        bool okA = false, okB = false;
        std::thread ta([&] { okA = skinRotorBlend(s.binding, s.palette, s.rest, a, 2); });
        std::thread tb([&] { okB = skinRotorBlend(s.binding, s.palette, s.rest, b, 2); });
        ta.join();
        tb.join();
        QVERIFY(okA && okB);
        QVERIFY(a == reference);
        QVERIFY(b == reference);
    }
};

QTEST_APPLESS_MAIN(RigSkinningThreadsTest)
#include "test_rig_skinning_threads.moc"
