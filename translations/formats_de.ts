<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>fourveo::formats</name>
    <message>
        <location filename="../plugins/formats/src/fourdo_format.cpp" line="+12"/>
        <source>4DO tetrahedral mesh</source>
        <translation>4DO-Tetraedernetz</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>%1: 4DO holds 4D tetrahedral meshes and this is a 3D triangle mesh; export it as OBJ instead</source>
        <translation>%1: 4DO enthält 4D-Tetraedernetze, dies ist ein 3D-Dreiecksnetz; exportieren Sie es stattdessen als OBJ</translation>
    </message>
    <message>
        <location filename="../plugins/formats/src/obj_format.cpp" line="+13"/>
        <source>Wavefront OBJ triangle mesh</source>
        <translation>Wavefront-OBJ-Dreiecksnetz</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Object name</source>
        <translation>Objektname</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The name on the file&apos;s `o` line</source>
        <translation>Der Name in der `o`-Zeile der Datei</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Normals</source>
        <translation>Normalen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write vn lines when the mesh has normals</source>
        <translation>vn-Zeilen schreiben, wenn das Netz Normalen hat</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Texture coordinates</source>
        <translation>Texturkoordinaten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write vt lines when the mesh has them</source>
        <translation>vt-Zeilen schreiben, wenn das Netz welche hat</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Segments</source>
        <translation>Segmente</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write feature edges as l lines</source>
        <translation>Merkmalskanten als l-Zeilen schreiben</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1: OBJ holds 3D triangle meshes; slice or project the 4D mesh first (fourveo-cli slice/project), or export it as 4DO</source>
        <translation>%1: OBJ enthält 3D-Dreiecksnetze; schneiden oder projizieren Sie das 4D-Netz zuerst (fourveo-cli slice/project) oder exportieren Sie es als 4DO</translation>
    </message>
    <message>
        <location filename="../plugins/formats/src/obj_import.cpp" line="+81"/>
        <source>vertex index %1 is out of range (the file has %2)</source>
        <translation>Eckpunktindex %1 liegt außerhalb des Bereichs (die Datei hat %2)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>texture coordinate index %1 is out of range (the file has %2)</source>
        <translation>Texturkoordinatenindex %1 liegt außerhalb des Bereichs (die Datei hat %2)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>normal index %1 is out of range (the file has %2)</source>
        <translation>Normalenindex %1 liegt außerhalb des Bereichs (die Datei hat %2)</translation>
    </message>
    <message>
        <location filename="../plugins/formats/src/obj_scan.cpp" line="+56"/>
        <source>binary data; this is not an OBJ text file</source>
        <translation>Binärdaten; dies ist keine OBJ-Textdatei</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>unknown statement &apos;%1&apos;</source>
        <translation>unbekannte Anweisung &apos;%1&apos;</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&apos;%1&apos; takes %2 numbers, found %3</source>
        <translation>&apos;%1&apos; nimmt %2 Zahlen, gefunden: %3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&apos;%1&apos; takes %2 to %3 numbers, found %4</source>
        <translation>&apos;%1&apos; nimmt %2 bis %3 Zahlen, gefunden: %4</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&apos;%1&apos; needs at least %2 vertices, found %3</source>
        <translation>&apos;%1&apos; braucht mindestens %2 Eckpunkte, gefunden: %3</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>a face with %1 vertices; at most %2 are supported</source>
        <translation>eine Fläche mit %1 Eckpunkten; höchstens %2 werden unterstützt</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&apos;%1&apos; is not a vertex reference like 3, 3/1, 3//2 or 3/1/2</source>
        <translation>&apos;%1&apos; ist kein Eckpunktverweis wie 3, 3/1, 3//2 oder 3/1/2</translation>
    </message>
    <message>
        <location filename="../plugins/formats/src/off4_format.cpp" line="+11"/>
        <source>4OFF polytope (Stella4D, miratope)</source>
        <translation>4OFF-Polytop (Stella4D, miratope)</translation>
    </message>
    <message>
        <location filename="../plugins/formats/src/progress.cpp" line="+13"/>
        <source>%1: cancelled</source>
        <translation>%1: abgebrochen</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Header comment</source>
        <translation>Kopfkommentar</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Written as # lines at the top of the file; empty: the program and version</source>
        <translation>Als #-Zeilen an den Anfang der Datei geschrieben; leer: Programm und Version</translation>
    </message>
    <message>
        <location filename="../plugins/formats/src/tesserxel_format.cpp" line="+17"/>
        <source>tesserxel 4D OBJ tetrahedral mesh (rename tesserxel&apos;s .obj files to .obj4)</source>
        <translation>tesserxel-4D-OBJ-Tetraedernetz (benennen Sie die .obj-Dateien von tesserxel in .obj4 um)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>1 vertex is</source>
        <translation>1 Eckpunkt ist</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 vertices are</source>
        <translation>%1 Eckpunkte sind</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>t index %1 is out of range (only %2 defined so far)</source>
        <translation>t-Index %1 liegt außerhalb des Bereichs (erst %2 bisher definiert)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>t has a bad index &apos;%1&apos;</source>
        <translation>t hat einen ungültigen Index &apos;%1&apos;</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>t has index 0 (indices are 1-based; negative ones count from the end)</source>
        <translation>t hat den Index 0 (Indizes beginnen bei 1; negative zählen vom Ende)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>t refers to vertex %1 but only %2 defined so far</source>
        <translation>t verweist auf Eckpunkt %1, aber erst %2 bisher definiert</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>v takes 4 coordinates (x y z w; w = 0 may be left out), found %1</source>
        <translation>v nimmt 4 Koordinaten (x y z w; w = 0 darf fehlen), gefunden: %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>t takes 4 vertex indices (a b c d), found %1</source>
        <translation>t nimmt 4 Eckpunktindizes (a b c d), gefunden: %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>f is a face: this is a tesserxel face mesh, and only tetrahedral meshes (t lines) are read</source>
        <translation>f ist eine Fläche: dies ist ein tesserxel-Flächennetz, gelesen werden nur Tetraedernetze (t-Zeilen)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>unknown keyword &apos;%1&apos; (tesserxel 4D OBJ has v, t and #; vn, vt, o, g, s, usemtl and mtllib are ignored)</source>
        <translation>unbekanntes Schlüsselwort &apos;%1&apos; (tesserxel-4D-OBJ kennt v, t und #; vn, vt, o, g, s, usemtl und mtllib werden übergangen)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>end of file and no tetrahedra (&apos;t a b c d&apos; lines)</source>
        <translation>Dateiende und keine Tetraeder (&apos;t a b c d&apos;-Zeilen)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1 degenerate tetrahedra (zero 3-volume or a repeated vertex)</source>
        <translation>%1 entartete Tetraeder (3-Volumen null oder ein wiederholter Eckpunkt)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the boundary is not closed (%1 faces belong to one tetrahedron, %2 to three or more)</source>
        <translation>der Rand ist nicht geschlossen (%1 Flächen gehören zu einem Tetraeder, %2 zu dreien oder mehr)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the boundary cannot be oriented consistently (%1 faces disagree)</source>
        <translation>der Rand lässt sich nicht einheitlich orientieren (%1 Flächen widersprechen sich)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the boundary does not enclose a positive 4-volume</source>
        <translation>der Rand umschließt kein positives 4-Volumen</translation>
    </message>
</context>
</TS>
