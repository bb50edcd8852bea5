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
        <location line="+23"/>
        <source>%1: 4DO holds 4D tetrahedral meshes and this is a 3D triangle mesh; export it as OBJ instead</source>
        <translation>%1: 4DO enthält 4D-Tetraedernetze, dies ist ein 3D-Dreiecksnetz; exportieren Sie es stattdessen als OBJ</translation>
    </message>
    <message>
        <location filename="../plugins/formats/src/obj_format.cpp" line="+13"/>
        <source>Wavefront OBJ triangle mesh</source>
        <translation>Wavefront-OBJ-Dreiecksnetz</translation>
    </message>
    <message>
        <location line="+34"/>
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
        <location filename="../plugins/formats/src/obj_import.cpp" line="+53"/>
        <source>vertex index %1 is out of range (the file has %2)</source>
        <translation>Eckpunktindex %1 liegt außerhalb des Bereichs (die Datei hat %2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>texture coordinate index %1 is out of range (the file has %2)</source>
        <translation>Texturkoordinatenindex %1 liegt außerhalb des Bereichs (die Datei hat %2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>normal index %1 is out of range (the file has %2)</source>
        <translation>Normalenindex %1 liegt außerhalb des Bereichs (die Datei hat %2)</translation>
    </message>
    <message>
        <location line="+272"/>
        <source>unknown statement &apos;%1&apos;</source>
        <translation>unbekannte Anweisung &apos;%1&apos;</translation>
    </message>
    <message>
        <location line="-119"/>
        <source>&apos;%1&apos; takes %2 numbers, found %3</source>
        <translation>&apos;%1&apos; nimmt %2 Zahlen, gefunden: %3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&apos;%1&apos; takes %2 to %3 numbers, found %4</source>
        <translation>&apos;%1&apos; nimmt %2 bis %3 Zahlen, gefunden: %4</translation>
    </message>
    <message>
        <location line="+34"/>
        <location line="+60"/>
        <source>&apos;%1&apos; needs at least %2 vertices, found %3</source>
        <translation>&apos;%1&apos; braucht mindestens %2 Eckpunkte, gefunden: %3</translation>
    </message>
    <message>
        <location line="-56"/>
        <source>a face with %1 vertices; at most %2 are supported</source>
        <translation>eine Fläche mit %1 Eckpunkten; höchstens %2 werden unterstützt</translation>
    </message>
    <message>
        <location line="-77"/>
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
        <location filename="../plugins/formats/src/off4_reader.cpp" line="+273"/>
        <source>%1: cancelled</source>
        <translation>%1: abgebrochen</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Header comment</source>
        <translation>Kopfkommentar</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Written as # lines at the top of the file; empty: the program and version</source>
        <translation>Als #-Zeilen an den Anfang der Datei geschrieben; leer: Programm und Version</translation>
    </message>
    <message>
        <location filename="../plugins/formats/src/tesserxel_format.cpp" line="+23"/>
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
        <location line="+161"/>
        <source>v takes 4 coordinates (x y z w; w = 0 may be left out), found %1</source>
        <translation>v nimmt 4 Koordinaten (x y z w; w = 0 darf fehlen), gefunden: %1</translation>
    </message>
    <message>
        <location line="+10"/>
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
        <location line="+25"/>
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
    <message>
        <location filename="../plugins/formats/src/off4_reader.cpp" line="-238"/>
        <source>vertex %1: coordinate</source>
        <translation>Eckpunkt %1: Koordinate</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>1 vertex</source>
        <translation>1 Eckpunkt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 vertices</source>
        <translation>%1 Eckpunkte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1 face</source>
        <translation>1 Fläche</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 faces</source>
        <translation>%1 Flächen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1 cell</source>
        <translation>1 Zelle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 cells</source>
        <translation>%1 Zellen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1 number</source>
        <translation>1 Zahl</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 numbers</source>
        <translation>%1 Zahlen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1 polygon</source>
        <translation>1 Polygon</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 polygons</source>
        <translation>%1 Polygone</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>face %1: the vertex count &apos;%2&apos; is not a non-negative integer</source>
        <translation>Fläche %1: die Eckpunktanzahl &apos;%2&apos; ist keine nichtnegative ganze Zahl</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>face %1 has %2, a face needs at least %3</source>
        <translation>Fläche %1 hat %2, eine Fläche braucht mindestens %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>face %1 says %2 but the line has %3 numbers after the count (only a colour of 1, 3 or 4 numbers may follow the indices)</source>
        <translation>Fläche %1 nennt %2, aber die Zeile hat %3 Zahlen nach der Anzahl (auf die Indizes darf nur eine Farbe aus 1, 3 oder 4 Zahlen folgen)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>face %1: vertex index &apos;%2&apos; is not a non-negative integer</source>
        <translation>Fläche %1: der Eckpunktindex &apos;%2&apos; ist keine nichtnegative ganze Zahl</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>face %1: vertex index %2 is out of range (the file has %3, numbered from 0)</source>
        <translation>Fläche %1: der Eckpunktindex %2 liegt außerhalb des Bereichs (die Datei hat %3, gezählt ab 0)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>face %1 repeats vertex %2</source>
        <translation>Fläche %1 wiederholt Eckpunkt %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>cell %1: the face count &apos;%2&apos; is not a non-negative integer</source>
        <translation>Zelle %1: die Flächenanzahl &apos;%2&apos; ist keine nichtnegative ganze Zahl</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>cell %1 has %2, a cell needs at least %3</source>
        <translation>Zelle %1 hat %2, eine Zelle braucht mindestens %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>cell %1 says %2 but the line has %3 numbers after the count (only a colour of 1, 3 or 4 numbers may follow the indices)</source>
        <translation>Zelle %1 nennt %2, aber die Zeile hat %3 Zahlen nach der Anzahl (auf die Indizes darf nur eine Farbe aus 1, 3 oder 4 Zahlen folgen)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>cell %1: face index &apos;%2&apos; is not a non-negative integer</source>
        <translation>Zelle %1: der Flächenindex &apos;%2&apos; ist keine nichtnegative ganze Zahl</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>cell %1: face index %2 is out of range (the file has %3, numbered from 0)</source>
        <translation>Zelle %1: der Flächenindex %2 liegt außerhalb des Bereichs (die Datei hat %3, gezählt ab 0)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>cell %1 repeats face %2</source>
        <translation>Zelle %1 wiederholt Fläche %2</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>the counts line has 3 numbers (V F E): this is geomview&apos;s 4OFF, whose 4 numbers per vertex are homogeneous 3D coordinates (x y z w is the 3D point x/w y/w z/w) and which lists polygons but no cells; a polygon surface in 3D encloses no 4D volume, so it cannot become a 4D solid (Fourveo reads the 4OFF of Stella4D and miratope, whose counts line is V F E C)</source>
        <translation>die Zeile mit den Anzahlen hat 3 Zahlen (V F E): dies ist das 4OFF von geomview, dessen 4 Zahlen je Eckpunkt homogene 3D-Koordinaten sind (x y z w ist der 3D-Punkt x/w y/w z/w) und das Polygone, aber keine Zellen auflistet; eine Polygonfläche im 3D umschließt kein 4D-Volumen und kann daher kein 4D-Körper werden (Fourveo liest das 4OFF von Stella4D und miratope, dessen Zeile mit den Anzahlen V F E C lautet)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the counts line has %1 numbers, 4OFF needs 4: V F E C (vertices, faces, edges, cells)</source>
        <translation>die Zeile mit den Anzahlen hat %1 Zahlen, 4OFF braucht 4: V F E C (Eckpunkte, Flächen, Kanten, Zellen)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>the file is empty, expected the header 4OFF</source>
        <translation>die Datei ist leer, erwartet wurde der Kopf 4OFF</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>expected the header 4OFF, found &apos;%1&apos; (a 3D OFF polyhedron header: a 3D surface has no 4D cells, so it cannot become a 4D solid)</source>
        <translation>erwartet wurde der Kopf 4OFF, gefunden: &apos;%1&apos; (der Kopf eines 3D-OFF-Polyeders: eine 3D-Oberfläche hat keine 4D-Zellen und kann daher kein 4D-Körper werden)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>expected the header 4OFF, found &apos;%1&apos;</source>
        <translation>erwartet wurde der Kopf 4OFF, gefunden: &apos;%1&apos;</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>end of file after the header, expected the counts V F E C</source>
        <translation>Dateiende nach dem Kopf, erwartet wurden die Anzahlen V F E C</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the counts V F E C must be non-negative integers, found &apos;%1&apos;</source>
        <translation>die Anzahlen V F E C müssen nichtnegative ganze Zahlen sein, gefunden: &apos;%1&apos;</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the count %1 is too large</source>
        <translation>die Anzahl %1 ist zu groß</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the counts say C = 0: this file lists %1 but no cells, a surface without the 3D cells that bound a 4D solid, so it cannot become a solid</source>
        <translation>die Anzahlen nennen C = 0: diese Datei listet %1, aber keine Zellen auf, eine Oberfläche ohne die 3D-Zellen, die einen 4D-Körper begrenzen, und kann daher kein Körper werden</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the counts say V = %1 and F = %2: cells need faces and faces need vertices</source>
        <translation>die Anzahlen nennen V = %1 und F = %2: Zellen brauchen Flächen und Flächen brauchen Eckpunkte</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>end of file after %1 of the %2 the counts announce</source>
        <translation>Dateiende nach %1 der %2, die die Anzahlen ankündigen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>vertex %1 has %2, a 4OFF vertex has 4 (x y z w)</source>
        <translation>Eckpunkt %1 hat %2, ein 4OFF-Eckpunkt hat 4 (x y z w)</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>unexpected content after the last of the %1 the counts announce</source>
        <translation>unerwarteter Inhalt nach der letzten der %1, die die Anzahlen ankündigen</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>%1: internal error: the tetrahedralised boundary is not valid (%2 degenerate tetrahedra, %3 unpaired faces, %4 misoriented faces, 4-volume %5)</source>
        <translation>%1: interner Fehler: der in Tetraeder zerlegte Rand ist ungültig (%2 entartete Tetraeder, %3 ungepaarte Flächen, %4 falsch orientierte Flächen, 4-Volumen %5)</translation>
    </message>
    <message>
        <location filename="../plugins/formats/src/tet_text_export.cpp" line="+29"/>
        <source>vertex %1 has a coordinate that is not a finite number</source>
        <translation>Eckpunkt %1 hat eine Koordinate, die keine endliche Zahl ist</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>%1: %2 holds 4D tetrahedral meshes and this is a 3D triangle mesh; export it as OBJ instead</source>
        <translation>%1: %2 enthält 4D-Tetraedernetze, dies ist ein 3D-Dreiecksnetz; exportieren Sie es stattdessen als OBJ</translation>
    </message>
</context>
<context>
    <name>fourveo::mesh</name>
    <message>
        <location filename="../libs/mesh/src/file_io.cpp" line="+48"/>
        <location line="+15"/>
        <source>is not a regular file</source>
        <translation>ist keine reguläre Datei</translation>
    </message>
    <message>
        <location line="-13"/>
        <location line="+218"/>
        <source>cannot open</source>
        <translation>kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="-212"/>
        <location line="+33"/>
        <source>cannot read</source>
        <translation>kann nicht gelesen werden</translation>
    </message>
    <message>
        <location line="-27"/>
        <source>is a directory</source>
        <translation>ist ein Ordner</translation>
    </message>
    <message>
        <location line="+114"/>
        <location line="+44"/>
        <source>cannot create</source>
        <translation>kann nicht angelegt werden</translation>
    </message>
    <message>
        <location line="-40"/>
        <location line="+49"/>
        <location line="+3"/>
        <location line="+7"/>
        <source>cannot write</source>
        <translation>kann nicht geschrieben werden</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+33"/>
        <source>cannot flush</source>
        <translation>kann nicht auf die Platte geschrieben werden</translation>
    </message>
    <message>
        <location line="-92"/>
        <location line="+65"/>
        <source>cannot close</source>
        <translation>kann nicht geschlossen werden</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>cannot replace</source>
        <translation>kann nicht ersetzt werden</translation>
    </message>
    <message>
        <location filename="../libs/mesh/src/fourdo_parser.cpp" line="+107"/>
        <source>vertex %1</source>
        <translation>Eckpunkt %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1 vertex is</source>
        <translation>ist erst 1 Eckpunkt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 vertices are</source>
        <translation>sind erst %1 Eckpunkte</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>normal %1</source>
        <translation>Normale %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1 normal is</source>
        <translation>ist erst 1 Normale</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 normals are</source>
        <translation>sind erst %1 Normalen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>texture coordinate %1</source>
        <translation>Texturkoordinate %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1 texture coordinate is</source>
        <translation>ist erst 1 Texturkoordinate</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 texture coordinates are</source>
        <translation>sind erst %1 Texturkoordinaten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>colour %1</source>
        <translation>Farbe %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1 colour is</source>
        <translation>ist erst 1 Farbe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 colours are</source>
        <translation>sind erst %1 Farben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>tetrahedron %1</source>
        <translation>Tetraeder %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1 tetrahedron is</source>
        <translation>ist erst 1 Tetraeder</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 tetrahedra are</source>
        <translation>sind erst %1 Tetraeder</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 has negative index %2 (indices are 0-based and non-negative; relative indices are not supported)</source>
        <translation>%1 hat den negativen Index %2 (Indizes zählen ab 0 und sind nicht negativ; relative Indizes werden nicht unterstützt)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 index %2 is too large</source>
        <translation>%1-Index %2 ist zu groß</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 has a bad index &apos;%2&apos;</source>
        <translation>%1 hat einen ungültigen Index &apos;%2&apos;</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 refers to %2 but only %3 defined so far</source>
        <translation>%1 verweist auf %2, aber bisher %3 definiert</translation>
    </message>
    <message>
        <location line="+95"/>
        <source>the 4DO header must be the first command of the file</source>
        <translation>der 4DO-Kopf muss der erste Befehl der Datei sein</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the 4DO header needs a version: &apos;4DO 1&apos;</source>
        <translation>der 4DO-Kopf braucht eine Version: &apos;4DO 1&apos;</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>unsupported 4DO version &apos;%1&apos; (only &apos;4DO 1&apos; is known)</source>
        <translation>nicht unterstützte 4DO-Version &apos;%1&apos; (bekannt ist nur &apos;4DO 1&apos;)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>unexpected &apos;%1&apos; after &apos;4DO 1&apos;</source>
        <translation>unerwartetes &apos;%1&apos; nach &apos;4DO 1&apos;</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>orient may be given only once</source>
        <translation>orient darf nur einmal angegeben werden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>orient must come before any vertex data, but &apos;%1&apos; came first</source>
        <translation>orient muss vor allen Eckpunktdaten stehen, aber &apos;%1&apos; kam zuerst</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>orient takes 4 signed axes (for example &apos;orient X Y Z W&apos;), found %1</source>
        <translation>orient nimmt 4 Achsen mit Vorzeichen (zum Beispiel &apos;orient X Y Z W&apos;), gefunden: %1</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>orient axis &apos;%1&apos; is not one of X Y Z W (optionally signed)</source>
        <translation>die orient-Achse &apos;%1&apos; ist keine von X Y Z W (wahlweise mit Vorzeichen)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>orient names axis %1 twice</source>
        <translation>orient nennt die Achse %1 zweimal</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>v takes 4 coordinates (x y z w), found %1</source>
        <translation>v nimmt 4 Koordinaten (x y z w), gefunden: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>v coordinate</source>
        <translation>v-Koordinate</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>too many vertices</source>
        <translation>zu viele Eckpunkte</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>vn takes 4 components (x y z w), found %1</source>
        <translation>vn nimmt 4 Komponenten (x y z w), gefunden: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>vn component</source>
        <translation>vn-Komponente</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>vt takes 3 texture coordinates (u v w), found %1</source>
        <translation>vt nimmt 3 Texturkoordinaten (u v w), gefunden: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>vt coordinate</source>
        <translation>vt-Koordinate</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>co takes 3 or 4 components (r g b [a], 0..255) or one 0xRRGGBB[AA] value, found &apos;%1&apos;</source>
        <translation>co nimmt 3 oder 4 Komponenten (r g b [a], 0..255) oder einen 0xRRGGBB[AA]-Wert, gefunden: &apos;%1&apos;</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>co value &apos;%1&apos; needs 6 or 8 hex digits (0xRRGGBB or 0xRRGGBBAA)</source>
        <translation>der co-Wert &apos;%1&apos; braucht 6 oder 8 Hexadezimalziffern (0xRRGGBB oder 0xRRGGBBAA)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>co value &apos;%1&apos; is not hexadecimal</source>
        <translation>der co-Wert &apos;%1&apos; ist nicht hexadezimal</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>co component %1 is out of range 0..255</source>
        <translation>die co-Komponente %1 liegt außerhalb des Bereichs 0..255</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>co component &apos;%1&apos; is not an integer 0..255 (or use one 0xRRGGBB[AA] value)</source>
        <translation>die co-Komponente &apos;%1&apos; ist keine ganze Zahl von 0..255 (oder verwenden Sie einen 0xRRGGBB[AA]-Wert)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>co takes 3 or 4 components (r g b [a]) or one 0xRRGGBB[AA] value, found %1</source>
        <translation>co nimmt 3 oder 4 Komponenten (r g b [a]) oder einen 0xRRGGBB[AA]-Wert, gefunden: %1</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>%1 needs at least the per-vertex list (for example &apos;%1 v&apos;)</source>
        <translation>%1 braucht mindestens die Liste je Eckpunkt (zum Beispiel &apos;%1 v&apos;)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 keyword &apos;%2&apos; is not one of v vn vt co</source>
        <translation>das %1-Schlüsselwort &apos;%2&apos; ist keins von v vn vt co</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: the slash-separated per-vertex list must come last</source>
        <translation>%1: die mit Schrägstrichen getrennte Liste je Eckpunkt muss zuletzt kommen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: &apos;v&apos; belongs to the per-vertex list (the last item)</source>
        <translation>%1: &apos;v&apos; gehört in die Liste je Eckpunkt (den letzten Eintrag)</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+10"/>
        <source>%1 lists &apos;%2&apos; twice</source>
        <translation>%1 nennt &apos;%2&apos; zweimal</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 gives &apos;%2&apos; both per tetrahedron and per vertex</source>
        <translation>%1 gibt &apos;%2&apos; sowohl je Tetraeder als auch je Eckpunkt an</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 gives &apos;%2&apos; both per polyline and per vertex</source>
        <translation>%1 gibt &apos;%2&apos; sowohl je Polylinie als auch je Eckpunkt an</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1: every vertex needs a position, the per-vertex list must include &apos;v&apos;</source>
        <translation>%1: jeder Eckpunkt braucht eine Position, die Liste je Eckpunkt muss &apos;v&apos; enthalten</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1 cannot change within a file: &apos;%2&apos; was set at line %3, now &apos;%4&apos;</source>
        <translation>%1 kann sich innerhalb einer Datei nicht ändern: &apos;%2&apos; wurde in Zeile %3 gesetzt, jetzt &apos;%4&apos;</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 &apos;%2&apos; comes after the first %3 (line %4), which used the default format &apos;v&apos;</source>
        <translation>%1 &apos;%2&apos; kommt nach dem ersten %3 (Zeile %4), das das Standardformat &apos;v&apos; verwendet hat</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>%1 vertex %2 &apos;%3&apos; has 1 field but the format &apos;%5&apos; needs %6 (all vertices use the same format)</source>
        <translation>%1-Eckpunkt %2 &apos;%3&apos; hat 1 Feld, aber das Format &apos;%5&apos; braucht %6 (alle Eckpunkte verwenden dasselbe Format)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 vertex %2 &apos;%3&apos; has %4 fields but the format &apos;%5&apos; needs %6 (all vertices use the same format)</source>
        <translation>%1-Eckpunkt %2 &apos;%3&apos; hat %4 Felder, aber das Format &apos;%5&apos; braucht %6 (alle Eckpunkte verwenden dasselbe Format)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 vertex %2 &apos;%3&apos; has an empty field</source>
        <translation>%1-Eckpunkt %2 &apos;%3&apos; hat ein leeres Feld</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>t takes %1 items with the format &apos;%2&apos; (4 vertices), found %3</source>
        <translation>t nimmt mit dem Format &apos;%2&apos; %1 Einträge (4 Eckpunkte), gefunden: %3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>t takes %1 items with the format &apos;%2&apos; (per-tetrahedron data, then 4 vertices), found %3</source>
        <translation>t nimmt mit dem Format &apos;%2&apos; %1 Einträge (Daten je Tetraeder, dann 4 Eckpunkte), gefunden: %3</translation>
    </message>
    <message>
        <location line="+34"/>
        <location filename="../libs/mesh/src/polytope_tetrahedralise.cpp" line="+702"/>
        <source>too many tetrahedra</source>
        <translation>zu viele Tetraeder</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>p needs at least 2 vertices with the format &apos;%1&apos;, found 1 item</source>
        <translation>p braucht mit dem Format &apos;%1&apos; mindestens 2 Eckpunkte, gefunden: 1 Eintrag</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>p needs at least 2 vertices with the format &apos;%1&apos;, found %2 items</source>
        <translation>p braucht mit dem Format &apos;%1&apos; mindestens 2 Eckpunkte, gefunden: %2 Einträge</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>p needs its per-polyline data and at least 2 vertices with the format &apos;%1&apos;, found 1 item</source>
        <translation>p braucht mit dem Format &apos;%1&apos; seine Daten je Polylinie und mindestens 2 Eckpunkte, gefunden: 1 Eintrag</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>p needs its per-polyline data and at least 2 vertices with the format &apos;%1&apos;, found %2 items</source>
        <translation>p braucht mit dem Format &apos;%1&apos; seine Daten je Polylinie und mindestens 2 Eckpunkte, gefunden: %2 Einträge</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>c needs at least one tetrahedron index</source>
        <translation>c braucht mindestens einen Tetraederindex</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+8"/>
        <source>mtllib needs a file name</source>
        <translation>mtllib braucht einen Dateinamen</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>mtllib name %1 has an unmatched quote</source>
        <translation>der mtllib-Name %1 hat ein Anführungszeichen ohne Gegenstück</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>mtllib name &apos;%1&apos; contains spaces and must be quoted</source>
        <translation>der mtllib-Name &apos;%1&apos; enthält Leerzeichen und muss in Anführungszeichen stehen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>mtllib name &apos;%1&apos; must not contain a quote</source>
        <translation>der mtllib-Name &apos;%1&apos; darf kein Anführungszeichen enthalten</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>mtllib name &apos;%1&apos; must not contain directories</source>
        <translation>der mtllib-Name &apos;%1&apos; darf keine Ordner enthalten</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>usemtl name &apos;%1&apos; must not contain a quote</source>
        <translation>der usemtl-Name &apos;%1&apos; darf kein Anführungszeichen enthalten</translation>
    </message>
    <message>
        <location line="+206"/>
        <source>unknown command &apos;%1&apos;</source>
        <translation>unbekannter Befehl &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../libs/mesh/src/file_io.cpp" line="-156"/>
        <location filename="../libs/mesh/src/text_scanner.cpp" line="+225"/>
        <source>the file contains a NUL byte (not a text file?)</source>
        <translation>die Datei enthält ein NUL-Byte (keine Textdatei?)</translation>
    </message>
    <message>
        <location filename="../libs/mesh/src/fourdo_parser.cpp" line="+17"/>
        <source>the file has no 4DO header: it is empty or only comments (a 4DO file starts with &apos;4DO 1&apos;)</source>
        <translation>die Datei hat keinen 4DO-Kopf: Sie ist leer oder enthält nur Kommentare (eine 4DO-Datei beginnt mit „4DO 1“)</translation>
    </message>
    <message>
        <location filename="../libs/mesh/src/polytope_tetrahedralise.cpp" line="-581"/>
        <source>the polytope has no cells</source>
        <translation>das Polytop hat keine Zellen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>face %1 has %2 vertices, a face needs at least 3</source>
        <translation>Fläche %1 hat %2 Eckpunkte, eine Fläche braucht mindestens 3</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>face %1 refers to vertex %2, which does not exist</source>
        <translation>Fläche %1 verweist auf Eckpunkt %2, den es nicht gibt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>face %1 repeats a vertex</source>
        <translation>Fläche %1 wiederholt einen Eckpunkt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>cell %1 has %2 faces, a polyhedral cell needs at least 4</source>
        <translation>Zelle %1 hat %2 Flächen, eine Polyederzelle braucht mindestens 4</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>cell %1 refers to face %2, which does not exist</source>
        <translation>Zelle %1 verweist auf Fläche %2, die es nicht gibt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>cell %1 repeats a face</source>
        <translation>Zelle %1 wiederholt eine Fläche</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>face %1 belongs to no cell; in a closed polytope every face is shared by exactly two cells</source>
        <translation>Fläche %1 gehört zu keiner Zelle; in einem geschlossenen Polytop teilen sich genau zwei Zellen jede Fläche</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>face %1 belongs to one cell only (cell %2); in a closed polytope every face is shared by exactly two cells</source>
        <translation>Fläche %1 gehört nur zu einer Zelle (Zelle %2); in einem geschlossenen Polytop teilen sich genau zwei Zellen jede Fläche</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>face %1 belongs to %2 cells (cells %3); in a closed polytope every face is shared by exactly two cells</source>
        <translation>Fläche %1 gehört zu %2 Zellen (Zellen %3); in einem geschlossenen Polytop teilen sich genau zwei Zellen jede Fläche</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>face %1 has the same vertices as face %2</source>
        <translation>Fläche %1 hat dieselben Eckpunkte wie Fläche %2</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>face %1 is degenerate: all its vertices are at the same point</source>
        <translation>Fläche %1 ist entartet: alle ihre Eckpunkte liegen im selben Punkt</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>face %1 is degenerate: its vertices lie on one line</source>
        <translation>Fläche %1 ist entartet: ihre Eckpunkte liegen auf einer Geraden</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>face %1 is not planar: vertex %2 lies %3 off the plane of the others</source>
        <translation>Fläche %1 ist nicht eben: Eckpunkt %2 liegt %3 neben der Ebene der übrigen</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>face %1 winds around its centre more than once but not as a star polygon: its centre does not see every edge the same way</source>
        <translation>Fläche %1 windet sich mehr als einmal um ihre Mitte, aber nicht als Sternpolygon: ihre Mitte sieht nicht jede Kante gleich</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>face %1 cannot be split into triangles: it is self-intersecting, or has corners in a straight line where no corner sees the whole face</source>
        <translation>Fläche %1 lässt sich nicht in Dreiecke zerlegen: sie schneidet sich selbst oder hat Ecken auf einer Geraden, von denen aus keine Ecke die ganze Fläche sieht</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>cell %1 is not closed: its edge %2-%3 belongs to %4 of its faces (a closed cell has each edge in exactly two)</source>
        <translation>Zelle %1 ist nicht geschlossen: ihre Kante %2-%3 gehört zu %4 ihrer Flächen (in einer geschlossenen Zelle liegt jede Kante in genau zweien)</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>cell %1 is not orientable (its faces cannot be wound consistently)</source>
        <translation>Zelle %1 ist nicht orientierbar (ihre Flächen lassen sich nicht einheitlich umlaufen)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>cell %1 is not one connected surface: its faces fall apart in pieces</source>
        <translation>Zelle %1 ist keine zusammenhängende Oberfläche: ihre Flächen zerfallen in Stücke</translation>
    </message>
    <message>
        <location line="+64"/>
        <source>cell %1 is degenerate: its vertices lie on one line</source>
        <translation>Zelle %1 ist entartet: ihre Eckpunkte liegen auf einer Geraden</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>cell %1 is degenerate: its vertices lie in one plane</source>
        <translation>Zelle %1 ist entartet: ihre Eckpunkte liegen in einer Ebene</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>cell %1 is not flat: vertex %2 lies %3 off the hyperplane of the others</source>
        <translation>Zelle %1 ist nicht flach: Eckpunkt %2 liegt %3 neben der Hyperebene der übrigen</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>cell %1 encloses no 3-volume</source>
        <translation>Zelle %1 umschließt kein 3-Volumen</translation>
    </message>
    <message>
        <location line="+140"/>
        <source>cell %1 is not star-shaped from its lowest vertex, its centroid or the mean of its vertices, so it cannot be coned into tetrahedra without inverting some; split it into star-shaped cells</source>
        <translation>Zelle %1 ist weder von ihrem niedrigsten Eckpunkt noch von ihrem Schwerpunkt oder dem Mittel ihrer Eckpunkte aus sternförmig und lässt sich daher nicht in Tetraeder zerlegen, ohne einige umzustülpen; teilen Sie sie in sternförmige Zellen</translation>
    </message>
    <message>
        <location line="+94"/>
        <source>the boundary is not closed: the triangle %1 %2 %3 (in cell %4) is not shared by exactly two tetrahedra</source>
        <translation>der Rand ist nicht geschlossen: das Dreieck %1 %2 %3 (in Zelle %4) gehört nicht zu genau zwei Tetraedern</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>the boundary cannot be oriented consistently (it is not orientable): cells %1 and %2 disagree across a shared triangle</source>
        <translation>der Rand lässt sich nicht einheitlich orientieren (er ist nicht orientierbar): die Zellen %1 und %2 widersprechen sich an einem gemeinsamen Dreieck</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>the boundary encloses no 4-volume: its cells fold onto each other (a flat or doubled-up polytope)</source>
        <translation>der Rand umschließt kein 4-Volumen: seine Zellen falten sich aufeinander (ein flaches oder doppelt gelegtes Polytop)</translation>
    </message>
    <message>
        <location filename="../libs/mesh/src/text_scanner.cpp" line="-155"/>
        <source>%1 &apos;%2&apos; is not a number</source>
        <translation>%1 &apos;%2&apos; ist keine Zahl</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&apos;%2&apos; is not a number</source>
        <translation>&apos;%2&apos; ist keine Zahl</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 &apos;%2&apos; is out of range</source>
        <translation>%1 &apos;%2&apos; liegt außerhalb des Wertebereichs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&apos;%2&apos; is out of range</source>
        <translation>&apos;%2&apos; liegt außerhalb des Wertebereichs</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 &apos;%2&apos; is not finite (NaN and infinity are invalid)</source>
        <translation>%1 &apos;%2&apos; ist nicht endlich (NaN und Unendlich sind ungültig)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&apos;%2&apos; is not finite (NaN and infinity are invalid)</source>
        <translation>&apos;%2&apos; ist nicht endlich (NaN und Unendlich sind ungültig)</translation>
    </message>
    <message>
        <location filename="../plugins/formats/src/obj_import.cpp" line="+245"/>
        <location filename="../libs/mesh/src/file_io.cpp" line="+12"/>
        <location filename="../libs/mesh/src/text_scanner.cpp" line="+288"/>
        <source>out of memory</source>
        <translation>nicht genug Arbeitsspeicher</translation>
    </message>
    <message>
        <location filename="../libs/mesh/src/float_range.cpp" line="+68"/>
        <source>normal %1 has %2 = %3</source>
        <translation>Normale %1 hat %2 = %3</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>texture coordinate %1 has %2 = %3</source>
        <translation>Texturkoordinate %1 hat %2 = %3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>vertex %1 has %2 = %3</source>
        <translation>Eckpunkt %1 hat %2 = %3</translation>
    </message>
    <message>
        <location filename="../libs/mesh/src/fourdo.cpp" line="+94"/>
        <source>4DO: %1, which is not a finite number</source>
        <translation>4DO: %1, und das ist keine endliche Zahl</translation>
    </message>
    <message>
        <location filename="../libs/mesh/src/obj.cpp" line="+88"/>
        <source>OBJ: %1, which single precision cannot hold</source>
        <translation>OBJ: %1, was einfache Genauigkeit nicht fassen kann</translation>
    </message>
</context>
</TS>
