// Frame sets: OpenCue's grammar (single frames, ranges, x/y steps, staggered ':'), A..B ranges,
// comma lists, and messages for every kind of bad spec.
#include <fourveo/viz/frame_set.h>

#include <QtTest>

using namespace fourveo::viz;

using Frames = std::vector<int>;
Q_DECLARE_METATYPE(Frames)
Q_DECLARE_METATYPE(std::vector<double>)

class VizFrameSetTest : public QObject {
    Q_OBJECT

private slots:
    void everyFormGivesItsFrames_data() {
        QTest::addColumn<QString>("spec");
        QTest::addColumn<Frames>("frames");
        QTest::newRow("single") << "7" << Frames{7};
        QTest::newRow("negative single") << "-3" << Frames{-3};
        QTest::newRow("zero") << "0" << Frames{0};
        QTest::newRow("range") << "1-5" << Frames{1, 2, 3, 4, 5};
        QTest::newRow("dots") << "1..5" << Frames{1, 2, 3, 4, 5};
        QTest::newRow("one-frame range") << "4-4" << Frames{4};
        QTest::newRow("falling range") << "5-1" << Frames{5, 4, 3, 2, 1};
        QTest::newRow("negative range") << "-5--2" << Frames{-5, -4, -3, -2};
        QTest::newRow("negative dots") << "-2..1" << Frames{-2, -1, 0, 1};
        QTest::newRow("every 3rd") << "1-10x3" << Frames{1, 4, 7, 10};
        QTest::newRow("every 3rd, end off the step") << "1-9x3" << Frames{1, 4, 7};
        QTest::newRow("dots with step") << "1..10x3" << Frames{1, 4, 7, 10};
        QTest::newRow("inverted step") << "1-10y3" << Frames{2, 3, 5, 6, 8, 9};
        QTest::newRow("falling step") << "10-1x-1" << Frames{10, 9, 8, 7, 6, 5, 4, 3, 2, 1};
        QTest::newRow("falling step 3") << "10-1x-3" << Frames{10, 7, 4, 1};
        QTest::newRow("falling inverted") << "10-1y-3" << Frames{9, 8, 6, 5, 3, 2};
        QTest::newRow("staggered 3") << "1-10:3" << Frames{1, 4, 7, 10, 2, 3, 5, 6, 8, 9};
        // OpenCue's own example: 1-10:5 == 1, 6, 3, 5, 7, 9, 2, 4, 8, 10.
        QTest::newRow("staggered 5") << "1-10:5" << Frames{1, 6, 3, 5, 7, 9, 2, 4, 8, 10};
        QTest::newRow("list") << "1-3,10,20-22" << Frames{1, 2, 3, 10, 20, 21, 22};
        QTest::newRow("list keeps order") << "9,1-2" << Frames{9, 1, 2};
        QTest::newRow("repeats kept once") << "1-4,3-6" << Frames{1, 2, 3, 4, 5, 6};
        QTest::newRow("spaces") << " 1-2 , 5 " << Frames{1, 2, 5};
        QTest::newRow("step on a one-frame range") << "3-3x2" << Frames{3};
    }
    void everyFormGivesItsFrames() {
        QFETCH(QString, spec);
        QFETCH(Frames, frames);
        Frames out;
        std::string error;
        QVERIFY2(parseFrameSet(spec.toStdString(), out, &error), error.c_str());
        QCOMPARE(out, frames);
        // The sub-frame grammar is a superset: every OpenCue set gives the same frames.
        std::vector<double> samples;
        QVERIFY2(parseFrameSamples(spec.toStdString(), samples, &error), error.c_str());
        QCOMPARE(samples, std::vector<double>(frames.begin(), frames.end()));
    }

    void subFramesComeInThousandths_data() {
        QTest::addColumn<QString>("spec");
        QTest::addColumn<std::vector<double>>("frames");
        QTest::newRow("quarter steps") << "1-2x0.25" << std::vector<double>{1, 1.25, 1.5, 1.75, 2};
        QTest::newRow("one sub-frame") << "12.5" << std::vector<double>{12.5};
        QTest::newRow("negative below one") << "-0.5" << std::vector<double>{-0.5};
        QTest::newRow("fractional ends, whole step")
            << "1.5-3.5" << std::vector<double>{1.5, 2.5, 3.5};
        QTest::newRow("falling sub-frames") << "2-1x-0.5" << std::vector<double>{2, 1.5, 1};
        QTest::newRow("three decimals")
            << "0-0.003x0.001" << std::vector<double>{0, 0.001, 0.002, 0.003};
        QTest::newRow("motion blur around frames")
            << "11.75,12,12.25" << std::vector<double>{11.75, 12, 12.25};
        QTest::newRow("repeats kept once") << "1-2x0.5,1.5" << std::vector<double>{1, 1.5, 2};
        QTest::newRow("whole y and : still work")
            << "1-6y2,7-9:2" << std::vector<double>{2, 4, 6, 7, 9, 8};
    }
    void subFramesComeInThousandths() {
        QFETCH(QString, spec);
        QFETCH(std::vector<double>, frames);
        std::vector<double> out;
        std::string error;
        QVERIFY2(parseFrameSamples(spec.toStdString(), out, &error), error.c_str());
        QCOMPARE(out, frames);
        // OpenCue's grammar has no sub-frames: the same spec is refused there.
        Frames whole;
        if (spec.contains(QLatin1Char('.')))
            QVERIFY(!parseFrameSet(spec.toStdString(), whole, &error));
    }

    void badSubFrameSpecsSayWhatIsWrong_data() {
        QTest::addColumn<QString>("spec");
        QTest::addColumn<QString>("message");
        QTest::newRow("four decimals") << "1-2x0.0001"
                                       << "'1-2x0.0001': sub-frames go down to thousandths";
        QTest::newRow("y with a fraction") << "1-10y0.5"
                                           << "'1-10y0.5': a y step and its range take whole";
        QTest::newRow("stagger from a sub-frame") << "1.5-10:2"
                                                  << "'1.5-10:2': a : step and its range take";
        QTest::newRow("dot without digits") << "1.-3"
                                            << "'1.-3': expected '-' or '..'";
        QTest::newRow("zero step") << "1-2x0.0"
                                   << "'1-2x0.0': the step must not be 0";
        QTest::newRow("direction") << "1-2x-0.5"
                                   << "a negative step needs a falling range (1 to 2)";
    }
    void badSubFrameSpecsSayWhatIsWrong() {
        QFETCH(QString, spec);
        QFETCH(QString, message);
        std::vector<double> out{42.0};
        std::string error;
        QVERIFY(!parseFrameSamples(spec.toStdString(), out, &error));
        QVERIFY2(QString::fromStdString(error).contains(message), error.c_str());
        QCOMPARE(out, std::vector<double>{42.0}); // left alone
    }

    void frameTextIsShortestAndWholeFramesHaveNoPoint() {
        QCOMPARE(frameText(12.0), std::string("12"));
        QCOMPARE(frameText(-3.0), std::string("-3"));
        QCOMPARE(frameText(12.25), std::string("12.25"));
        QCOMPARE(frameText(0.001), std::string("0.001"));
    }

    void badSpecsSayWhatIsWrong_data() {
        QTest::addColumn<QString>("spec");
        QTest::addColumn<QString>("message");
        QTest::newRow("empty") << ""
                               << "the frame set is empty";
        QTest::newRow("blank") << "  "
                               << "the frame set is empty";
        QTest::newRow("empty entry") << "1,,3"
                                     << "'1,,3': entry 2 is empty";
        QTest::newRow("trailing comma") << "1-3,"
                                        << "'1-3,': entry 2 is empty";
        QTest::newRow("word") << "abc"
                              << "'abc': expected a frame number at 'abc'";
        QTest::newRow("no end") << "1-"
                                << "'1-': expected an end frame at the end";
        QTest::newRow("bad end") << "1-b"
                                 << "'1-b': expected an end frame at 'b'";
        QTest::newRow("step without range")
            << "5x2"
            << "'5x2': expected '-' or '..' and an end frame after 5";
        QTest::newRow("missing step") << "1-10x"
                                      << "'1-10x': expected a step after 'x' at the end";
        QTest::newRow("zero step") << "1-10x0"
                                   << "'1-10x0': the step must not be 0";
        QTest::newRow("zero stagger") << "1-10:0"
                                      << "'1-10:0': the step must not be 0";
        QTest::newRow("negative step rising")
            << "1-10x-1"
            << "'1-10x-1': a negative step needs a falling range (1 to 10)";
        QTest::newRow("positive step falling")
            << "10-1x2"
            << "'10-1x2': a positive step needs a rising range (10 to 1)";
        QTest::newRow("unknown step kind")
            << "1-10z2"
            << "'1-10z2': unexpected 'z' (a step is written x3, y3 or :3)";
        QTest::newRow("junk after step") << "1-10x2x"
                                         << "'1-10x2x': unexpected 'x' after the step";
        QTest::newRow("y1 selects nothing")
            << "1-10y1"
            << "'1-10y1': selects no frames (y1 drops every frame x1 keeps)";
        QTest::newRow("huge number") << "99999999999"
                                     << "'99999999999': the number 99999999999 is too large";
        QTest::newRow("too many") << "1-20000000"
                                  << "'1-20000000': more than 10000000 frames";
        QTest::newRow("plus sign") << "+5"
                                   << "'+5': expected a frame number at '+5'";
        QTest::newRow("decimal") << "1.5"
                                 << "'1.5': expected '-' or '..' and an end frame after 1";
    }
    void badSpecsSayWhatIsWrong() {
        QFETCH(QString, spec);
        QFETCH(QString, message);
        Frames out{42};
        std::string error;
        QVERIFY(!parseFrameSet(spec.toStdString(), out, &error));
        QCOMPARE(QString::fromStdString(error), message);
        QCOMPARE(out, Frames{42}); // untouched
    }

    void aLowerLimitRefusesEveryKindOfEntryPastIt_data() {
        QTest::addColumn<QString>("spec");
        QTest::addColumn<QString>("message");
        QTest::newRow("range") << "1-11"
                               << "'1-11': more than 10 frames";
        QTest::newRow("every 2nd") << "1-30x2"
                                   << "'1-30x2': more than 10 frames";
        QTest::newRow("inverted") << "1-11y2"
                                  << "'1-11y2': more than 10 frames";
        QTest::newRow("staggered") << "1-11:2"
                                   << "'1-11:2': more than 10 frames";
        QTest::newRow("the list") << "1-6,11-16"
                                  << "'1-6,11-16': more than 10 frames";
    }
    void aLowerLimitRefusesEveryKindOfEntryPastIt() {
        // The fuzz target (tests/fuzz) runs with a limit of its own, so each input stays fast.
        QFETCH(QString, spec);
        QFETCH(QString, message);
        Frames out{42};
        std::string error;
        QVERIFY(!parseFrameSet(spec.toStdString(), out, &error, 10));
        QCOMPARE(QString::fromStdString(error), message);
        QCOMPARE(out, Frames{42});
        QVERIFY(parseFrameSet("1-10", out, &error, 10));
        QCOMPARE(out.size(), std::size_t(10));
    }

    void frameRangeCountsUpByTheStep() {
        QCOMPARE(frameRange(1, 10, 4), (Frames{1, 5, 9}));
        QCOMPARE(frameRange(-2, 0), (Frames{-2, -1, 0}));
        QVERIFY(frameRange(5, 1).empty());
        QVERIFY(frameRange(1, 5, 0).empty());
    }
};

QTEST_GUILESS_MAIN(VizFrameSetTest)
#include "test_viz_frame_set.moc"
