// The 3D scene's meshes, read straight from the OSG graph (no GL context needed): every
// triangle of every lit body is wound counter-clockwise seen from the side its normals point to.
// The view culls back faces (the software renderer then skips the hidden half of every body and
// the table's underside), so a triangle wound the other way would be a hole in the picture.
#include <QtTest>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/NodeVisitor>
#include <osg/PrimitiveSet>

#include "rrw/presets.hpp"
#include "view3d/truck_scene.hpp"

namespace {

struct Winding : osg::NodeVisitor {
  Winding() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
  std::size_t meshes = 0, triangles = 0, inward = 0, degenerate = 0;
  std::size_t vertices = 0;

  void apply(osg::Geode& geode) override {
    for (unsigned i = 0; i < geode.getNumDrawables(); ++i)
      if (auto* g = dynamic_cast<osg::Geometry*>(geode.getDrawable(i))) check(*g);
    traverse(geode);
  }

  void check(osg::Geometry& g) {
    auto* v = dynamic_cast<osg::Vec3Array*>(g.getVertexArray());
    auto* n = dynamic_cast<osg::Vec3Array*>(g.getNormalArray());
    if (!v || !n || g.getNormalBinding() != osg::Geometry::BIND_PER_VERTEX) return;  // unlit marks
    ++meshes;
    vertices += v->size();
    for (unsigned p = 0; p < g.getNumPrimitiveSets(); ++p) {
      auto* e = dynamic_cast<osg::DrawElementsUInt*>(g.getPrimitiveSet(p));
      QVERIFY(e);
      QCOMPARE(e->getMode(), static_cast<GLenum>(GL_TRIANGLES));
      for (std::size_t t = 0; t + 2 < e->size(); t += 3) {
        const unsigned ia = (*e)[t], ib = (*e)[t + 1], ic = (*e)[t + 2];
        const osg::Vec3 a = (*v)[ia], b = (*v)[ib], c = (*v)[ic];
        const osg::Vec3 face = (b - a) ^ (c - a);
        ++triangles;
        if (face.length() < 1e-12f) {
          ++degenerate;
          continue;
        }
        const osg::Vec3 normal = (*n)[ia] + (*n)[ib] + (*n)[ic];
        if (face * normal <= 0) ++inward;
      }
    }
  }
};

}  // namespace

class TestTruckSceneGeometry : public QObject {
  Q_OBJECT

 private slots:
  void everyLitTriangleFacesOutwards() {
    rrw::ui::TruckScene scene(rrw::thesisParameterSet().values);
    Winding w;
    scene.root()->accept(w);
    qInfo("%zu lit meshes, %zu triangles, %zu vertices", w.meshes, w.triangles, w.vertices);
    // Wheels, axles, marks, rollers, shafts, sideframes, springs, bolster, lug, bar, table,
    // stands, arrows: at least twenty meshes, all of them checked.
    QVERIFY(w.meshes >= 20);
    QVERIFY(w.triangles > 10000);
    QCOMPARE(w.inward, std::size_t{0});
    QCOMPARE(w.degenerate, std::size_t{0});
  }

  void aWiderGaugeIsWoundTheSameWay() {
    rrw::Parameters p = rrw::thesisParameterSet().values;
    p.half_gauge += 0.04;
    p.wheel_radius *= 1.2;
    rrw::ui::TruckScene scene(p);
    Winding w;
    scene.root()->accept(w);
    QCOMPARE(w.inward, std::size_t{0});
  }
};

QTEST_MAIN(TestTruckSceneGeometry)
#include "test_truck_scene_geometry.moc"
