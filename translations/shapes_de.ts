<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>fourveo::shapes</name>
    <message>
        <location filename="../plugins/shapes/basic_generators.cpp" line="+10"/>
        <source>Hypercube</source>
        <translation>Hyperwürfel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tesseract [-size/2, size/2]^4: 8 cubic cells, 32 edges</source>
        <translation>Tesserakt [-Größe/2, Größe/2]^4: 8 Würfelzellen, 32 Kanten</translation>
    </message>
    <message>
        <location line="+2"/>
        <location filename="../plugins/shapes/polytope_generators.cpp" line="+88"/>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edge length</source>
        <translation>Kantenlänge</translation>
    </message>
    <message>
        <location line="+4"/>
        <location filename="../plugins/shapes/curved_generators.cpp" line="+47"/>
        <location line="+18"/>
        <location line="+45"/>
        <location line="+21"/>
        <source>Segments</source>
        <translation>Segmente</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Subdivisions per edge of each cubic cell: 48*segments^3 tetrahedra</source>
        <translation>Unterteilungen je Kante jeder Würfelzelle: 48*Segmente^3 Tetraeder</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Hypersphere</source>
        <translation>Hypersphäre</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tessellated 3-sphere with all vertices on the given radius and radial vertex normals</source>
        <translation>Zerlegte 3-Sphäre, alle Eckpunkte auf dem gegebenen Radius, mit radialen Eckpunktnormalen</translation>
    </message>
    <message>
        <location line="+3"/>
        <location filename="../plugins/shapes/curved_generators.cpp" line="-89"/>
        <location line="+19"/>
        <location line="+44"/>
        <location line="+22"/>
        <source>Radius</source>
        <translation>Radius</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Radius of the 3-sphere</source>
        <translation>Radius der 3-Sphäre</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Hypercrystal</source>
        <translation>Hyperkristall</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Prism over a regular dodecahedron, extruded along w (the paper&apos;s hypercrystal)</source>
        <translation>Prisma über einem regelmäßigen Dodekaeder, entlang w extrudiert (der Hyperkristall des Artikels)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Edge</source>
        <translation>Kante</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edge length of the dodecahedron</source>
        <translation>Kantenlänge des Dodekaeders</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../plugins/shapes/curved_generators.cpp" line="-83"/>
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../plugins/shapes/curved_generators.cpp" line="+1"/>
        <source>Extent along w, centred on w = 0</source>
        <translation>Ausdehnung entlang w, zentriert auf w = 0</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>5-cell (pentachoron)</source>
        <translation>5-Zeller (Pentachoron)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Regular 4-simplex: 5 tetrahedral cells</source>
        <translation>Regelmäßiges 4-Simplex: 5 Tetraederzellen</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+9"/>
        <location filename="../plugins/shapes/polytope_generators.cpp" line="-36"/>
        <location line="+12"/>
        <source>Circumradius</source>
        <translation>Umkugelradius</translation>
    </message>
    <message>
        <location line="-8"/>
        <location line="+9"/>
        <source>Distance from the centre to each vertex</source>
        <translation>Abstand vom Mittelpunkt zu jedem Eckpunkt</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>16-cell (hexadecachoron)</source>
        <translation>16-Zeller (Hexadekachoron)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Regular 16-cell with vertices +-circumradius*e_i: 16 tetrahedral cells</source>
        <translation>Regelmäßiger 16-Zeller mit den Eckpunkten +-Umkugelradius*e_i: 16 Tetraederzellen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>24-cell (icositetrachoron)</source>
        <translation>24-Zeller (Ikositetrachoron)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Regular 24-cell with vertices the permutations of (+-1, +-1, 0, 0)*scale: 24 octahedral cells</source>
        <translation>Regelmäßiger 24-Zeller, dessen Eckpunkte die Permutationen von (+-1, +-1, 0, 0)*Maßstab sind: 24 Oktaederzellen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Scale</source>
        <translation>Maßstab</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scale of the (+-1, +-1, 0, 0) vertices</source>
        <translation>Maßstab der Eckpunkte (+-1, +-1, 0, 0)</translation>
    </message>
    <message>
        <location filename="../plugins/shapes/curved_generators.cpp" line="-24"/>
        <source>Duocylinder</source>
        <translation>Duozylinder</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Disk in xy times disk in zw: two solid tori meeting in a flat torus</source>
        <translation>Kreisscheibe in xy mal Kreisscheibe in zw: zwei Volltori, die sich in einem flachen Torus treffen</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+53"/>
        <source>Radius XY</source>
        <translation>Radius XY</translation>
    </message>
    <message>
        <location line="-52"/>
        <location line="+37"/>
        <source>Radius of the disk in the xy plane</source>
        <translation>Radius der Kreisscheibe in der xy-Ebene</translation>
    </message>
    <message>
        <location line="-36"/>
        <location line="+55"/>
        <source>Radius ZW</source>
        <translation>Radius ZW</translation>
    </message>
    <message>
        <location line="-54"/>
        <source>Radius of the disk in the zw plane</source>
        <translation>Radius der Kreisscheibe in der zw-Ebene</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+59"/>
        <source>Segments XY</source>
        <translation>Segmente XY</translation>
    </message>
    <message>
        <location line="-58"/>
        <location line="+59"/>
        <location line="+44"/>
        <source>Edges around the xy circle</source>
        <translation>Kanten um den xy-Kreis</translation>
    </message>
    <message>
        <location line="-102"/>
        <location line="+59"/>
        <source>Segments ZW</source>
        <translation>Segmente ZW</translation>
    </message>
    <message>
        <location line="-58"/>
        <location line="+59"/>
        <source>Edges around the zw circle</source>
        <translation>Kanten um den zw-Kreis</translation>
    </message>
    <message>
        <location line="-52"/>
        <source>Spherinder</source>
        <translation>Sphärinder</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ball in xyz extruded along w: a sphere times a segment, capped by two balls</source>
        <translation>Kugel in xyz, entlang w extrudiert: eine Sphäre mal eine Strecke, abgeschlossen von zwei Kugeln</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Radius of the ball</source>
        <translation>Radius der Kugel</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+63"/>
        <source>Edges around the sphere&apos;s equator (half as many pole to pole)</source>
        <translation>Kanten um den Äquator der Sphäre (halb so viele von Pol zu Pol)</translation>
    </message>
    <message>
        <location line="-55"/>
        <source>Cubinder</source>
        <translation>Kubinder</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Disk in xy times square in zw: a circle times a square, and four flat disks times the square&apos;s edges</source>
        <translation>Kreisscheibe in xy mal Quadrat in zw: ein Kreis mal ein Quadrat und vier flache Kreisscheiben mal den Kanten des Quadrats</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Side</source>
        <translation>Seite</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Side of the square in the zw plane</source>
        <translation>Seite des Quadrats in der zw-Ebene</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Edges around the circle</source>
        <translation>Kanten um den Kreis</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Tiger</source>
        <translation>Tiger</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>(|xy| - R1)^2 + (|zw| - R2)^2 &lt;= r^2 with r &lt; min(R1, R2): a 3-torus boundary</source>
        <translation>(|xy| - R1)^2 + (|zw| - R2)^2 &lt;= r^2 mit r &lt; min(R1, R2): ein 3-Torus als Rand</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>R1: radius of the circle swept in the xy plane</source>
        <translation>R1: Radius des in der xy-Ebene umlaufenden Kreises</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>R2: radius of the circle swept in the zw plane</source>
        <translation>R2: Radius des in der zw-Ebene umlaufenden Kreises</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+23"/>
        <location line="+22"/>
        <source>Tube Radius</source>
        <translation>Röhrenradius</translation>
    </message>
    <message>
        <location line="-44"/>
        <source>r: radius of the tube, below R1 and R2</source>
        <translation>r: Radius der Röhre, kleiner als R1 und R2</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+23"/>
        <location line="+19"/>
        <source>Tube Segments</source>
        <translation>Röhrensegmente</translation>
    </message>
    <message>
        <location line="-41"/>
        <source>Edges around the tube</source>
        <translation>Kanten um die Röhre</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Spheritorus</source>
        <translation>Sphäritorus</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>(|xyz| - R)^2 + w^2 &lt;= r^2 with r &lt; R: a sphere in xyz swept by a circle, boundary S^2 x S^1</source>
        <translation>(|xyz| - R)^2 + w^2 &lt;= r^2 mit r &lt; R: eine Sphäre in xyz, von einem Kreis überstrichen, Rand S^2 x S^1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>R: radius of the sphere swept in xyz</source>
        <translation>R: Radius der in xyz überstrichenen Sphäre</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>r: radius of the tube circle, below R</source>
        <translation>r: Radius des Röhrenkreises, kleiner als R</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Edges around the tube circle</source>
        <translation>Kanten um den Röhrenkreis</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Torisphere</source>
        <translation>Torisphäre</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>(|xy| - R)^2 + z^2 + w^2 &lt;= r^2 with r &lt; R: a circle in xy swept by a sphere, boundary S^1 x S^2</source>
        <translation>(|xy| - R)^2 + z^2 + w^2 &lt;= r^2 mit r &lt; R: ein Kreis in xy, von einer Sphäre überstrichen, Rand S^1 x S^2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>R: radius of the circle swept in xy</source>
        <translation>R: Radius des in xy überstrichenen Kreises</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>r: radius of the tube sphere, below R</source>
        <translation>r: Radius der Röhrensphäre, kleiner als R</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Edges around the tube sphere&apos;s equator (half as many pole to pole)</source>
        <translation>Kanten um den Äquator der Röhrensphäre (halb so viele von Pol zu Pol)</translation>
    </message>
    <message>
        <location filename="../plugins/shapes/polytope_generators.cpp" line="-44"/>
        <source>Duoprism</source>
        <translation>Duoprisma</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Product of a regular p-gon (xy) and a regular q-gon (zw): p q-gonal prisms and q p-gonal prisms as cells</source>
        <translation>Produkt eines regelmäßigen p-Ecks (xy) und eines regelmäßigen q-Ecks (zw): p q-eckige und q p-eckige Prismen als Zellen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Sides p</source>
        <translation>Seiten p</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Number of sides of the polygon in the xy plane</source>
        <translation>Seitenzahl des Vielecks in der xy-Ebene</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Sides q</source>
        <translation>Seiten q</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Number of sides of the polygon in the zw plane</source>
        <translation>Seitenzahl des Vielecks in der zw-Ebene</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Radius p</source>
        <translation>Radius p</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Circumradius of the p-gon (centre to vertex)</source>
        <translation>Umkreisradius des p-Ecks (Mittelpunkt bis Ecke)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Radius q</source>
        <translation>Radius q</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Circumradius of the q-gon (centre to vertex)</source>
        <translation>Umkreisradius des q-Ecks (Mittelpunkt bis Ecke)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>120-cell (hecatonicosachoron)</source>
        <translation>120-Zeller (Hekatonikosachoron)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Regular 120-cell, standard coordinates: 120 dodecahedral cells, 1200 edges</source>
        <translation>Regelmäßiger 120-Zeller in Standardkoordinaten: 120 Dodekaederzellen, 1200 Kanten</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Distance from the centre to each vertex (edge = circumradius / (phi^2 sqrt 2))</source>
        <translation>Abstand vom Mittelpunkt zu jedem Eckpunkt (Kante = Umkugelradius / (phi^2 sqrt 2))</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>600-cell (hexacosichoron)</source>
        <translation>600-Zeller (Hexakosichoron)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Regular 600-cell, standard coordinates: 600 tetrahedral cells, 720 edges</source>
        <translation>Regelmäßiger 600-Zeller in Standardkoordinaten: 600 Tetraederzellen, 720 Kanten</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Distance from the centre to each vertex (edge = circumradius / phi)</source>
        <translation>Abstand vom Mittelpunkt zu jedem Eckpunkt (Kante = Umkugelradius / phi)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Hypercube grid</source>
        <translation>Hyperwürfelgitter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nx*ny*nz*nw separate tesseracts on a grid centred on the origin</source>
        <translation>nx*ny*nz*nw einzelne Tesserakte auf einem Gitter um den Ursprung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Count x</source>
        <translation>Anzahl x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Number of hypercubes along x</source>
        <translation>Anzahl der Hyperwürfel entlang x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Count y</source>
        <translation>Anzahl y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Number of hypercubes along y</source>
        <translation>Anzahl der Hyperwürfel entlang y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Count z</source>
        <translation>Anzahl z</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Number of hypercubes along z</source>
        <translation>Anzahl der Hyperwürfel entlang z</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Count w</source>
        <translation>Anzahl w</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Number of hypercubes along w</source>
        <translation>Anzahl der Hyperwürfel entlang w</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Edge length of each hypercube</source>
        <translation>Kantenlänge jedes Hyperwürfels</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Spacing</source>
        <translation>Abstand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distance between neighbouring hypercube centres (at least the size)</source>
        <translation>Abstand benachbarter Hyperwürfelmittelpunkte (mindestens die Größe)</translation>
    </message>
    <message>
        <location filename="../plugins/shapes/generator.cpp" line="+42"/>
        <source>%1: out of memory</source>
        <translation>%1: nicht genug Speicher</translation>
    </message>
</context>
</TS>
