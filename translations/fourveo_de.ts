<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>fourveo::doc</name>
    <message>
        <location filename="../libs/document/src/animation_commands.cpp" line="+100"/>
        <location filename="../libs/document/src/skin_commands.cpp" line="+205"/>
        <source>%1: no node %2</source>
        <translation>%1: Kein Knoten %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: %2 has no key at %3</source>
        <translation>%1: %2 hat keinen Schlüssel bei %3</translation>
    </message>
    <message>
        <location line="+105"/>
        <source>lock: no channels given</source>
        <translation>Sperren: Keine Kanäle angegeben</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>lock: no node %1</source>
        <translation>Sperren: Kein Knoten %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>lock: %1 has no channel %2</source>
        <translation>Sperren: %1 hat keinen Kanal %2</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>set key: no keys given</source>
        <translation>Schlüssel setzen: Keine Schlüssel angegeben</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>set key: no node %1</source>
        <translation>Schlüssel setzen: Kein Knoten %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+82"/>
        <source>set key: %1 is not keyable</source>
        <translation>Schlüssel setzen: %1 kann nicht geschlüsselt werden</translation>
    </message>
    <message>
        <location line="-77"/>
        <location line="+28"/>
        <source>set key: the frame is not finite</source>
        <translation>Schlüssel setzen: Das Bild ist keine endliche Zahl</translation>
    </message>
    <message>
        <location line="-24"/>
        <source>set key: %1 is not a valid %2</source>
        <translation>Schlüssel setzen: %1 ist kein gültiger Wert für %2</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>set values: nothing to set</source>
        <translation>Werte setzen: nichts zu setzen</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>%1 does not turn %2: its rotor track does</source>
        <translation>%1 dreht %2 nicht: das tut seine Rotorspur</translation>
    </message>
    <message>
        <location line="+91"/>
        <source>delete keys: no keys given</source>
        <translation>Schlüssel löschen: Keine Schlüssel angegeben</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>delete keys</source>
        <translation>Schlüssel löschen</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>move keys: no keys given</source>
        <translation>Schlüssel verschieben: Keine Schlüssel angegeben</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>move keys: the offsets are not finite</source>
        <translation>Schlüssel verschieben: Die Versätze sind keine endlichen Zahlen</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>move keys</source>
        <translation>Schlüssel verschieben</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>move keys: %1 is not a valid %2</source>
        <translation>Schlüssel verschieben: %1 ist kein gültiger Wert für %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>move keys: %1 already has a key at %2</source>
        <translation>Schlüssel verschieben: %1 hat bereits einen Schlüssel an Bild %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>move keys: cannot place the key at %1</source>
        <translation>Schlüssel verschieben: Der Schlüssel kann nicht an Bild %1 platziert werden</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>tangents: no keys given</source>
        <translation>Tangenten: Keine Schlüssel angegeben</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>tangents</source>
        <translation>Tangenten</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>tangents: the in vector needs finite numbers and x &gt;= 0</source>
        <translation>Tangenten: Der Eingangsvektor benötigt endliche Zahlen und x &gt;= 0</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>tangents: the out vector needs finite numbers and x &gt;= 0</source>
        <translation>Tangenten: Der Ausgangsvektor benötigt endliche Zahlen und x &gt;= 0</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>euler filter: no node %1</source>
        <translation>Euler-Filter: Kein Knoten %1</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>infinity: no channels given</source>
        <translation>Unendlich: Keine Kanäle angegeben</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>infinity: no curve on node %1 %2</source>
        <translation>Unendlich: Keine Kurve an Knoten %1 %2</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>weighted: no channels given</source>
        <translation>Gewichtet: Keine Kanäle angegeben</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>weighted: no curve on node %1 %2</source>
        <translation>Gewichtet: Keine Kurve an Knoten %1 %2</translation>
    </message>
    <message>
        <location line="-268"/>
        <location line="+287"/>
        <source>rotor key: no node with a 4D rotation %1</source>
        <translation>Rotorschlüssel: Kein Knoten %1 mit einer 4D-Drehung</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>rotor key: the frame is not finite</source>
        <translation>Rotorschlüssel: Das Bild ist keine endliche Zahl</translation>
    </message>
    <message>
        <location line="-282"/>
        <location line="+17"/>
        <location line="+272"/>
        <source>rotor key: the rotor is not finite</source>
        <translation>Rotorschlüssel: Der Rotor enthält nicht endliche Werte</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>convert rotation: no node with a 4D rotation %1</source>
        <translation>Drehung umwandeln: Kein Knoten %1 mit einer 4D-Drehung</translation>
    </message>
    <message>
        <location line="+64"/>
        <source>rotor keys: node %1 has no rotor keys</source>
        <translation>Rotorschlüssel: Knoten %1 hat keine Rotorschlüssel</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>rotor keys: no frames given</source>
        <translation>Rotorschlüssel: Keine Bilder angegeben</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>rotor keys: %1 has no rotor key at %2</source>
        <translation>Rotorschlüssel: %1 hat keinen Rotorschlüssel an Bild %2</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>look at: no camera %1</source>
        <translation>Ausrichten: Keine Kamera %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>look at: From, To, Up and Over are degenerate</source>
        <translation>Ausrichten: From, To, Up und Over sind entartet</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>look at: %1</source>
        <translation>Ausrichten: %1</translation>
    </message>
    <message>
        <location filename="../libs/document/src/node_commands.cpp" line="+55"/>
        <source>add node: 3D objects are imported (ImportMeshCommand)</source>
        <translation>Knoten hinzufügen: 3D-Objekte werden importiert (ImportMeshCommand)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>add node: IK handles are made for a chain (CreateIkHandleCommand)</source>
        <translation>Knoten hinzufügen: IK-Griffe werden für eine Kette angelegt (CreateIkHandleCommand)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>add node: only 4D shapes have a generator</source>
        <translation>Knoten hinzufügen: Nur 4D-Formen haben einen Generator</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>add node: a 4D shape needs a generator (or ImportMeshCommand)</source>
        <translation>Knoten hinzufügen: Eine 4D-Form braucht einen Generator (oder ImportMeshCommand)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>add node: no shape source</source>
        <translation>Knoten hinzufügen: Keine Formquelle</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>add node: %1: %2</source>
        <translation>Knoten hinzufügen: %1: %2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>add node: no parent node %1</source>
        <translation>Knoten hinzufügen: Kein übergeordneter Knoten %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>add node: a %1 cannot go under %2</source>
        <translation>Knoten hinzufügen: Ein Knoten vom Typ %1 kann %2 nicht untergeordnet werden</translation>
    </message>
    <message>
        <location line="+52"/>
        <location line="+28"/>
        <source>delete: %1</source>
        <translation>Löschen: %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>delete: %1 moves the skin of %2; unbind it first</source>
        <translation>Löschen: %1 bewegt die Skin von %2; lösen Sie sie zuerst</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>duplicate: %1</source>
        <translation>Duplizieren: %1</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>rename: no node %1</source>
        <translation>Umbenennen: Kein Knoten %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>rename: the name is empty</source>
        <translation>Umbenennen: Der Name ist leer</translation>
    </message>
    <message>
        <location line="+24"/>
        <location line="+46"/>
        <location line="+4"/>
        <source>parent: %1</source>
        <translation>Unterordnen: %1</translation>
    </message>
    <message>
        <location line="-45"/>
        <source>parent: no node %1</source>
        <translation>Unterordnen: Kein Knoten %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>parent: %1 cannot go under itself</source>
        <translation>Unterordnen: %1 kann nicht sich selbst untergeordnet werden</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>parent: a %1 cannot go under %2</source>
        <translation>Unterordnen: Ein Knoten vom Typ %1 kann %2 nicht untergeordnet werden</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>parent: %1 is in the chain of the IK handle %2; delete the handle first</source>
        <translation>Unterordnen: %1 gehört zur Kette des IK-Griffs %2; löschen Sie zuerst den Griff</translation>
    </message>
    <message>
        <location filename="../libs/document/src/value_commands.cpp" line="+48"/>
        <source>set attribute: need one value per target</source>
        <translation>Attribut setzen: Es wird ein Wert pro Ziel benötigt</translation>
    </message>
    <message>
        <location filename="../libs/document/src/animation_commands.cpp" line="-484"/>
        <location filename="../libs/document/src/value_commands.cpp" line="+8"/>
        <source>set attribute: no %1</source>
        <translation>Attribut setzen: %1 existiert nicht</translation>
    </message>
    <message>
        <location line="+5"/>
        <location filename="../libs/document/src/value_commands.cpp" line="+5"/>
        <source>set attribute: %1 has no channel %2</source>
        <translation>Attribut setzen: %1 hat keinen Kanal %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <location filename="../libs/document/src/value_commands.cpp" line="+5"/>
        <source>set attribute: %1 is not a valid %2</source>
        <translation>Attribut setzen: %1 ist kein gültiger Wert für %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <location filename="../libs/document/src/value_commands.cpp" line="+9"/>
        <source>set attribute: %1.%2 given twice</source>
        <translation>Attribut setzen: %1.%2 ist doppelt angegeben</translation>
    </message>
    <message>
        <location filename="../libs/document/src/value_commands.cpp" line="+25"/>
        <source>rotation mode: no %1</source>
        <translation>Drehmodus: %1 existiert nicht</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>rotation mode: %1 is a 3D object (Euler channels only)</source>
        <translation>Drehmodus: %1 ist ein 3D-Objekt (nur Euler-Kanäle)</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>change shape: no 4D shape %1</source>
        <translation>Form ändern: %1 ist keine 4D-Form</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>change shape: a generator id is needed</source>
        <translation>Form ändern: Eine Generator-ID wird benötigt</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>change shape: %1 is bound to a skin; unbind it first</source>
        <translation>Form ändern: %1 ist an eine Skin gebunden; lösen Sie sie zuerst</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>change shape: no shape source</source>
        <translation>Form ändern: Keine Formquelle</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>change shape: %1: %2</source>
        <translation>Form ändern: %1: %2</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>time settings: need finite start &lt;= end and fps &gt; 0</source>
        <translation>Zeiteinstellungen: Benötigt werden endliche Werte mit Start &lt;= Ende und fps &gt; 0</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>active camera: no camera %1</source>
        <translation>Aktive Kamera: %1 ist keine Kamera</translation>
    </message>
    <message>
        <location filename="../libs/document/src/edit_rules.cpp" line="+33"/>
        <source>no nodes given</source>
        <translation>Keine Knoten angegeben</translation>
    </message>
    <message>
        <location line="+5"/>
        <location filename="../libs/document/src/skin_commands.cpp" line="-83"/>
        <source>no node %1</source>
        <translation>Kein Knoten %1</translation>
    </message>
    <message>
        <location line="+92"/>
        <source>%1: the transform is singular</source>
        <translation>%1: Die Transformation ist singulär</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>%1: the transform needs %2, which a %3 does not have</source>
        <translation>%1: Die Transformation braucht %2, das ein %3 nicht hat</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: no 4D rotation</source>
        <translation>%1: Keine 4D-Drehung</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>%1 is locked</source>
        <translation>%1 ist gesperrt</translation>
    </message>
    <message>
        <location filename="../libs/document/src/actions.cpp" line="+33"/>
        <location line="+24"/>
        <location line="+3"/>
        <location line="+21"/>
        <source>group: %1</source>
        <translation>Gruppieren: %1</translation>
    </message>
    <message>
        <location line="-43"/>
        <source>group: 3D objects cannot go under a 4D group</source>
        <translation>Gruppieren: 3D-Objekte können nicht unter eine 4D-Gruppe</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>ungroup: no group %1</source>
        <translation>Gruppierung aufheben: Keine Gruppe %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+29"/>
        <source>ungroup: %1</source>
        <translation>Gruppierung aufheben: %1</translation>
    </message>
    <message>
        <location filename="../libs/document/src/keying.cpp" line="+68"/>
        <source>Nothing selected to key.</source>
        <translation>Nichts ausgewählt, das geschlüsselt werden könnte.</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>The selection has no key at this frame.</source>
        <translation>Die Auswahl hat an diesem Bild keinen Schlüssel.</translation>
    </message>
    <message>
        <location filename="../libs/document/src/scene_writer.cpp" line="+77"/>
        <source>node &apos;%1&apos;</source>
        <translation>Knoten &apos;%1&apos;</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>node &apos;%1&apos;, channel %2</source>
        <translation>Knoten &apos;%1&apos;, Kanal %2</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>node &apos;%1&apos;, rotation keys</source>
        <translation>Knoten &apos;%1&apos;, Rotationsschlüssel</translation>
    </message>
    <message>
        <location line="+93"/>
        <source>node &apos;%1&apos;, joint</source>
        <translation>Knoten &apos;%1&apos;, Gelenk</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>node &apos;%1&apos;, skin</source>
        <translation>Knoten &apos;%1&apos;, Skin</translation>
    </message>
    <message>
        <location line="+84"/>
        <source>node &apos;%1&apos;, mesh4</source>
        <translation>Knoten &apos;%1&apos;, mesh4</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>node &apos;%1&apos;, parameter %2</source>
        <translation>Knoten &apos;%1&apos;, Parameter %2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>node &apos;%1&apos;, mesh3</source>
        <translation>Knoten &apos;%1&apos;, mesh3</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>the views</source>
        <translation>die Ansichten</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>the time settings</source>
        <translation>die Zeiteinstellungen</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>%1: %2, which is not a finite number; a scene file holds finite numbers only, so nothing was written</source>
        <translation>%1: %2, und das ist keine endliche Zahl; eine Szenendatei enthält nur endliche Zahlen, darum wurde nichts geschrieben</translation>
    </message>
    <message>
        <location filename="../libs/document/src/ik_handle_commands.cpp" line="+30"/>
        <source>%1: no joint %2</source>
        <translation>%1: kein Gelenk %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: %2 is a %3, not a joint4</source>
        <translation>%1: %2 ist ein %3, kein joint4</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: the end joint %2 does not hang from a middle joint (the chain must be root → middle → end)</source>
        <translation>%1: Das Endgelenk %2 hängt an keinem mittleren Gelenk (die Kette muss Wurzel → Mitte → Ende sein)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: the middle joint %2 hangs from %3, not from the root joint %4 (the chain must be root → middle → end)</source>
        <translation>%1: Das mittlere Gelenk %2 hängt an %3, nicht am Wurzelgelenk %4 (die Kette muss Wurzel → Mitte → Ende sein)</translation>
    </message>
    <message>
        <location filename="../libs/document/src/skin.cpp" line="+39"/>
        <source>a skin needs at least one joint</source>
        <translation>Eine Skin braucht mindestens ein Gelenk</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>joint %1 is listed twice</source>
        <translation>Gelenk %1 ist zweimal aufgeführt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 bind matrices for %2 joints</source>
        <translation>%1 Bindungsmatrizen für %2 Gelenke</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 bind poses for %2 joints</source>
        <translation>%1 Bindungsposen für %2 Gelenke</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>joint %1: the bind matrix is not a finite, invertible affine matrix</source>
        <translation>Gelenk %1: Die Bindungsmatrix ist keine endliche, invertierbare affine Matrix</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>joint %1: a bind pose value is not finite</source>
        <translation>Gelenk %1: Ein Wert der Bindungspose ist nicht endlich</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the shape&apos;s bind matrix is not a finite, invertible affine matrix</source>
        <translation>Die Bindungsmatrix der Form ist keine endliche, invertierbare affine Matrix</translation>
    </message>
    <message>
        <location filename="../libs/document/src/skin_commands.cpp" line="-80"/>
        <source>no joints given</source>
        <translation>Keine Gelenke angegeben</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>no joint %1</source>
        <translation>Kein Gelenk %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 is a %2, not a joint4</source>
        <translation>%1 ist ein %2, kein joint4</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 is listed twice</source>
        <translation>%1 ist zweimal aufgeführt</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>joint attributes: %1 is not a joint4</source>
        <translation>Gelenkattribute: %1 ist kein joint4</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>joint attributes: %1: an orient angle is not finite</source>
        <translation>Gelenkattribute: %1: Ein Ausrichtungswinkel ist nicht endlich</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>joint attributes: %1: the radius must be a number &gt; 0</source>
        <translation>Gelenkattribute: %1: Der Radius muss eine Zahl &gt; 0 sein</translation>
    </message>
    <message>
        <location line="+23"/>
        <location line="+126"/>
        <source>bind skin: %1</source>
        <translation>Skin binden: %1</translation>
    </message>
    <message>
        <location line="-117"/>
        <source>%1 is a %2; only a 4D shape (shape4) has a skin</source>
        <translation>%1 ist ein %2; nur eine 4D-Form (shape4) hat eine Skin</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 has no mesh</source>
        <translation>%1 hat kein Netz</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the maximum influences must be at least 1</source>
        <translation>Die maximalen Einflüsse müssen mindestens 1 sein</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>bind skin: %1: bone heat weights failed (%2); closest distance weights instead</source>
        <translation>Skin binden: %1: Gewichte durch Knochenwärme fehlgeschlagen (%2); stattdessen Gewichte nach nächster Entfernung</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1: %2 is a %3; only a 4D shape (shape4) has a skin</source>
        <translation>%1: %2 ist ein %3; nur eine 4D-Form (shape4) hat eine Skin</translation>
    </message>
    <message>
        <location line="+7"/>
        <location filename="../libs/document/src/skin_weight_edits.cpp" line="+35"/>
        <source>%1: %2 has no skin</source>
        <translation>%1: %2 hat keine Skin</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>bind skin: no skin given</source>
        <translation>Skin binden: Keine Skin angegeben</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>bind skin: the skin&apos;s weights do not fit %1&apos;s mesh</source>
        <translation>Skin binden: Die Gewichte der Skin passen nicht zum Netz von %1</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>skin weights: %1: %2</source>
        <translation>Skin-Gewichte: %1: %2</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>skinning method: %1: %2</source>
        <translation>Skinning-Methode: %1: %2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>max influences: expected at least 1</source>
        <translation>Max. Einflüsse: mindestens 1 erwartet</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>max influences: %1: %2</source>
        <translation>Max. Einflüsse: %1: %2</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>go to bind pose: %1 has no skin</source>
        <translation>Zur Bindungspose: %1 hat keine Skin</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+27"/>
        <source>go to bind pose: %1</source>
        <translation>Zur Bindungspose: %1</translation>
    </message>
    <message>
        <location filename="../libs/document/src/skin_weight_edits.cpp" line="-4"/>
        <source>%1: select a skinned 4D shape</source>
        <translation>%1: Wählen Sie eine gebundene 4D-Form aus</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>%1: %2: nothing to change</source>
        <translation>%1: %2: Nichts zu ändern</translation>
    </message>
    <message>
        <location line="+34"/>
        <location line="+23"/>
        <location line="+17"/>
        <location line="+46"/>
        <source>%1: %2: %3</source>
        <translation>%1: %2: %3</translation>
    </message>
    <message>
        <location line="-42"/>
        <source>%1: %2: no weight is below %3</source>
        <translation>%1: %2: Kein Gewicht liegt unter %3</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>%1: axis %2 is not 0 to 3</source>
        <translation>%1: Achse %2 liegt nicht zwischen 0 und 3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: %2 has no mesh to find counterparts in</source>
        <translation>%1: %2 hat kein Netz, in dem Gegenstücke zu finden wären</translation>
    </message>
</context>
<context>
    <name>fourveo::doc::Commands</name>
    <message>
        <location filename="../libs/document/src/actions.cpp" line="-59"/>
        <source>Group</source>
        <translation>Gruppieren</translation>
    </message>
    <message>
        <location line="+35"/>
        <location line="+37"/>
        <source>Ungroup</source>
        <translation>Gruppierung aufheben</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Show</source>
        <translation>Einblenden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hide</source>
        <translation>Ausblenden</translation>
    </message>
    <message>
        <location filename="../libs/document/src/animation_commands.cpp" line="-108"/>
        <source>Lock Channels</source>
        <translation>Kanäle sperren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unlock Channels</source>
        <translation>Kanäle entsperren</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Set Key</source>
        <translation>Schlüssel setzen</translation>
    </message>
    <message>
        <location line="-99"/>
        <source>%1 nodes</source>
        <translation>%1 Knoten</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Set Key on %1 at %2</source>
        <translation>Schlüssel auf %1 bei %2 setzen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Set Rotation Key on %1 at %2</source>
        <translation>Rotationsschlüssel auf %1 bei %2 setzen</translation>
    </message>
    <message>
        <location line="+270"/>
        <location filename="../libs/document/src/keying.cpp" line="+4"/>
        <source>Delete Keys</source>
        <translation>Schlüssel löschen</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Move Keys</source>
        <translation>Schlüssel verschieben</translation>
    </message>
    <message>
        <location line="+68"/>
        <source>Change Tangents</source>
        <translation>Tangenten ändern</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>Euler Filter</source>
        <translation>Euler-Filter</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Change Infinity</source>
        <translation>Unendlich ändern</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Weighted Tangents</source>
        <translation>Gewichtete Tangenten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Non-weighted Tangents</source>
        <translation>Ungewichtete Tangenten</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Set Rotation Key</source>
        <translation>Rotorschlüssel setzen</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Convert Rotation</source>
        <translation>Drehung umwandeln</translation>
    </message>
    <message>
        <location line="+65"/>
        <source>Delete Rotation Keys</source>
        <translation>Rotorschlüssel löschen</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Look At</source>
        <translation>Ausrichten</translation>
    </message>
    <message>
        <location filename="../libs/document/src/node_commands.cpp" line="-269"/>
        <source>Add %1</source>
        <translation>%1 hinzufügen</translation>
    </message>
    <message>
        <location line="+80"/>
        <source>Import 4D Mesh</source>
        <translation>4D-Netz importieren</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Import 3D Mesh</source>
        <translation>3D-Netz importieren</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <location line="+77"/>
        <source>Duplicate</source>
        <translation>Duplizieren</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Rename</source>
        <translation>Umbenennen</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Parent</source>
        <translation>Unterordnen</translation>
    </message>
    <message>
        <location filename="../libs/document/src/animation_commands.cpp" line="-622"/>
        <location filename="../libs/document/src/value_commands.cpp" line="-176"/>
        <source>Set %1</source>
        <translation>%1 setzen</translation>
    </message>
    <message>
        <location filename="../libs/document/src/value_commands.cpp" line="+9"/>
        <source>Set Attributes</source>
        <translation>Attribute setzen</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>Set Rotation Mode</source>
        <translation>Drehmodus festlegen</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Change Shape</source>
        <translation>Form ändern</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>Set Frame Range</source>
        <translation>Bildbereich festlegen</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Set Active Camera</source>
        <translation>Aktive Kamera festlegen</translation>
    </message>
    <message>
        <location filename="../libs/document/src/skin_commands.cpp" line="-316"/>
        <source>Joint Attributes</source>
        <translation>Gelenkattribute</translation>
    </message>
    <message>
        <location line="+154"/>
        <source>Bind Skin</source>
        <translation>Skin binden</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Unbind Skin</source>
        <translation>Skin lösen</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Set Skin Weights</source>
        <translation>Skin-Gewichte setzen</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Skinning Method</source>
        <translation>Skinning-Methode</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Max Influences</source>
        <translation>Max. Einflüsse</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Go to Bind Pose</source>
        <translation>Zur Bindungspose</translation>
    </message>
    <message>
        <location filename="../libs/document/src/skin_weight_edits.cpp" line="-59"/>
        <source>Skin Weight %1[%2] %3 = %4</source>
        <translation>Skin-Gewicht %1[%2] %3 = %4</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Normalize Weights</source>
        <translation>Gewichte normalisieren</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Prune Small Weights</source>
        <translation>Kleine Gewichte entfernen</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Mirror Skin Weights</source>
        <translation>Skin-Gewichte spiegeln</translation>
    </message>
</context>
<context>
    <name>fourveo::modelling</name>
    <message>
        <location filename="../libs/modelling/src/operators.cpp" line="+168"/>
        <source>Segments</source>
        <translation>Segmente</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>steps around the full turn (more: rounder, heavier)</source>
        <translation>Schritte für die volle Umdrehung (mehr: runder, schwerer)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Axis plane</source>
        <translation>Achsenebene</translation>
    </message>
    <message>
        <location line="+250"/>
        <source>Centred</source>
        <translation>Zentriert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>from w = -height/2 to height/2 (off: from w = 0 to height)</source>
        <translation>von w = -Höhe/2 bis Höhe/2 (aus: von w = 0 bis Höhe)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Prism (product with a segment)</source>
        <translation>Prisma (Produkt mit einer Strecke)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Extrudes the solid along w: the solid × a segment. The caps need each separate piece of the solid star-shaped, without hollows.</source>
        <translation>Extrudiert den Körper entlang w: der Körper × eine Strecke. Für die Deckel muss jedes einzelne Stück des Körpers sternförmig sein, ohne Hohlräume.</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+11"/>
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <location line="-10"/>
        <source>length along w</source>
        <translation>Länge entlang w</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Pyramid</source>
        <translation>Pyramide</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cones the solid (at w = 0) to an apex at w = height above its centroid. The base needs each separate piece of the solid star-shaped, without hollows.</source>
        <translation>Führt den Körper (bei w = 0) kegelförmig zu einer Spitze bei w = Höhe über seinem Schwerpunkt. Für die Grundfläche muss jedes einzelne Stück des Körpers sternförmig sein, ohne Hohlräume.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the apex&apos;s w</source>
        <translation>das w der Spitze</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Apex offset x</source>
        <translation>Versatz der Spitze x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the apex&apos;s x minus the solid&apos;s centroid&apos;s</source>
        <translation>x der Spitze minus x des Schwerpunkts</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Apex offset y</source>
        <translation>Versatz der Spitze y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the apex&apos;s y minus the solid&apos;s centroid&apos;s</source>
        <translation>y der Spitze minus y des Schwerpunkts</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Apex offset z</source>
        <translation>Versatz der Spitze z</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the apex&apos;s z minus the solid&apos;s centroid&apos;s</source>
        <translation>z der Spitze minus z des Schwerpunkts</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Spin</source>
        <translation>Rotation</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Revolves the solid a full turn around a plane through the origin; the third axis turns into w. The solid must lie on one side of the plane (it may touch it).</source>
        <translation>Dreht den Körper eine volle Umdrehung um eine Ebene durch den Ursprung; die dritte Achse wird zu w. Der Körper muss auf einer Seite der Ebene liegen (er darf sie berühren).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the fixed plane: xy turns z into w, yz turns x, zx turns y</source>
        <translation>die feste Ebene: bei xy wird z zu w, bei yz x, bei zx y</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Product with a circle</source>
        <translation>Produkt mit einem Kreis</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The solid × a circle: the solid revolved around a plane at distance radius from its centroid (a ball gives a spheritorus), centred on the solid.</source>
        <translation>Der Körper × ein Kreis: der Körper, gedreht um eine Ebene im Abstand Radius von seinem Schwerpunkt (eine Kugel ergibt einen Sphäritorus), um den Körper zentriert.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Radius</source>
        <translation>Radius</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>from the solid&apos;s centroid to the axis plane</source>
        <translation>vom Schwerpunkt des Körpers bis zur Achsenebene</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the plane of the axis: xy turns z into w, yz turns x, zx turns y</source>
        <translation>die Ebene der Achse: bei xy wird z zu w, bei yz x, bei zx y</translation>
    </message>
</context>
<context>
    <name>fourveo::rig</name>
    <message>
        <location filename="../libs/rig/src/automatic_weights.cpp" line="+34"/>
        <source>there are no bones</source>
        <translation>Es gibt keine Knochen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>bone %1 (joint %2) has non-finite ends</source>
        <translation>Knochen %1 (Gelenk %2) hat nicht endliche Enden</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>vertex %1 has a non-finite position</source>
        <translation>Eckpunkt %1 hat eine nicht endliche Position</translation>
    </message>
    <message>
        <location line="+13"/>
        <location filename="../libs/rig/src/centres_of_rotation.cpp" line="+57"/>
        <source>tetrahedron %1: vertex %2 is past the mesh</source>
        <translation>Tetraeder %1: Eckpunkt %2 liegt hinter dem Netz</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>tetrahedron %1 repeats vertex %2</source>
        <translation>Tetraeder %1 wiederholt Eckpunkt %2</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>the boundary has no tetrahedra</source>
        <translation>Der Rand hat keine Tetraeder</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>the boundary is not a closed manifold: triangle (%1, %2, %3) belongs to %4 tetrahedra instead of 2</source>
        <translation>Der Rand ist keine geschlossene Mannigfaltigkeit: Dreieck (%1, %2, %3) gehört zu %4 statt 2 Tetraedern</translation>
    </message>
    <message>
        <location line="+153"/>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+165"/>
        <location filename="../libs/rig/src/skin_weights.cpp" line="+81"/>
        <location line="+129"/>
        <source>maximum influences %1 is below 1</source>
        <translation>Maximale Einflüsse %1 liegt unter 1</translation>
    </message>
    <message>
        <location line="-159"/>
        <source>the prune threshold is negative or NaN</source>
        <translation>Die Schwelle zum Entfernen ist negativ oder NaN</translation>
    </message>
    <message>
        <location line="+62"/>
        <source>vertex %1 sees no bone (every segment to a bone crosses the boundary): bone heat needs the bones inside the solid</source>
        <translation>Eckpunkt %1 sieht keinen Knochen (jede Strecke zu einem Knochen kreuzt den Rand): Knochenwärme braucht die Knochen im Inneren des Körpers</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>the heat equation&apos;s factorisation failed (the boundary&apos;s Laplacian is degenerate)</source>
        <translation>Die Faktorisierung der Wärmegleichung ist fehlgeschlagen (der Laplace-Operator des Randes ist entartet)</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>the heat equation&apos;s solve failed for joint %1</source>
        <translation>Das Lösen der Wärmegleichung ist für Gelenk %1 fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>the dropoff must be positive</source>
        <translation>Der Abfall muss positiv sein</translation>
    </message>
    <message>
        <location filename="../libs/rig/src/centres_of_rotation.cpp" line="-13"/>
        <source>the similarity width sigma must be positive</source>
        <translation>Die Ähnlichkeitsbreite Sigma muss positiv sein</translation>
    </message>
    <message>
        <location filename="../libs/rig/src/joint.cpp" line="+26"/>
        <source>%1 parents for %2 local matrices</source>
        <translation>%1 Eltern für %2 lokale Matrizen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>joint %1: parent %2 does not come before it</source>
        <translation>Gelenk %1: Elternteil %2 steht nicht davor</translation>
    </message>
    <message>
        <location filename="../libs/rig/src/skin_weights.cpp" line="-177"/>
        <source>vertex %1: weight of joint %2 is %3</source>
        <translation>Eckpunkt %1: Gewicht von Gelenk %2 ist %3</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>vertex %1: weight of joint %2 is negative (%3)</source>
        <translation>Eckpunkt %1: Gewicht von Gelenk %2 ist negativ (%3)</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>the weights have no rows but the mesh has %1 vertices</source>
        <translation>Die Gewichte haben keine Zeilen, aber das Netz hat %1 Eckpunkte</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>the offsets do not span the entries (first %1, last %2, entries %3)</source>
        <translation>Die Versätze umfassen die Einträge nicht (erster %1, letzter %2, Einträge %3)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>vertex %1: offsets decrease</source>
        <translation>Eckpunkt %1: Die Versätze nehmen ab</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>vertex %1: has weights but the mesh has only %1 vertices</source>
        <translation>Eckpunkt %1: hat Gewichte, aber das Netz hat nur %1 Eckpunkte</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>vertex %1: has no weights (the table has %1 rows)</source>
        <translation>Eckpunkt %1: hat keine Gewichte (die Tabelle hat %1 Zeilen)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>vertex %1: has no influences</source>
        <translation>Eckpunkt %1: hat keine Einflüsse</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>vertex %1: has %2 influences, more than the maximum %3</source>
        <translation>Eckpunkt %1: hat %2 Einflüsse, mehr als das Maximum %3</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+256"/>
        <source>vertex %1: joint %2 is unknown (the skeleton has %3 joints)</source>
        <translation>Eckpunkt %1: Gelenk %2 ist unbekannt (das Skelett hat %3 Gelenke)</translation>
    </message>
    <message>
        <location line="-244"/>
        <source>vertex %1: joint %2 is listed twice</source>
        <translation>Eckpunkt %1: Gelenk %2 ist zweimal aufgeführt</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>vertex %1: weights sum to 0</source>
        <translation>Eckpunkt %1: Die Gewichte ergeben zusammen 0</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>vertex %1: weights are not sorted heaviest first (joint %2 after joint %3)</source>
        <translation>Eckpunkt %1: Die Gewichte sind nicht absteigend sortiert (Gelenk %2 nach Gelenk %3)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>vertex %1: weights sum to %2, not 1</source>
        <translation>Eckpunkt %1: Die Gewichte ergeben zusammen %2, nicht 1</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>vertex %1: has no positive weight</source>
        <translation>Eckpunkt %1: hat kein positives Gewicht</translation>
    </message>
    <message>
        <location line="+52"/>
        <location line="+98"/>
        <source>prune threshold %1 is negative or NaN</source>
        <translation>Schwelle zum Entfernen %1 ist negativ oder NaN</translation>
    </message>
    <message>
        <location line="-80"/>
        <location line="+97"/>
        <source>vertex %1: is past the table&apos;s %2 vertices</source>
        <translation>Eckpunkt %1: liegt hinter den %2 Eckpunkten der Tabelle</translation>
    </message>
    <message>
        <location line="-64"/>
        <source>the mirror plane&apos;s normal is zero or not finite</source>
        <translation>Die Normale der Spiegelebene ist null oder nicht endlich</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>joint %1 mirrors to joint %2, past the %3 joints</source>
        <translation>Gelenk %1 wird auf Gelenk %2 gespiegelt, hinter den %3 Gelenken</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>vertex %1: weight %2 is outside 0 to 1</source>
        <translation>Eckpunkt %1: Gewicht %2 liegt außerhalb von 0 bis 1</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>vertex %1: joint %2 is its only influence: there is no other joint to take the rest of the weight</source>
        <translation>Eckpunkt %1: Gelenk %2 ist sein einziger Einfluss: Kein anderes Gelenk kann den Rest des Gewichts übernehmen</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>vertex %1: is past the mesh&apos;s %2 vertices</source>
        <translation>Eckpunkt %1: liegt hinter den %2 Eckpunkten des Netzes</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>mirror: no vertex on the negative side to mirror onto</source>
        <translation>Spiegeln: Kein Eckpunkt auf der negativen Seite, auf den gespiegelt werden kann</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>mirror: no vertex on the positive side to mirror onto</source>
        <translation>Spiegeln: Kein Eckpunkt auf der positiven Seite, auf den gespiegelt werden kann</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>mirror: no vertex on the positive side to take the weights from</source>
        <translation>Spiegeln: Kein Eckpunkt auf der positiven Seite, von dem die Gewichte kommen könnten</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>mirror: no vertex on the negative side to take the weights from</source>
        <translation>Spiegeln: Kein Eckpunkt auf der negativen Seite, von dem die Gewichte kommen könnten</translation>
    </message>
    <message>
        <location filename="../libs/rig/src/skinning.cpp" line="+62"/>
        <source>the palette has %1 joints, the binding %2</source>
        <translation>Die Palette hat %1 Gelenke, die Bindung %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>skinning %1 vertices into %2 for a binding of %3</source>
        <translation>Skinning von %1 Eckpunkten in %2 für eine Bindung von %3</translation>
    </message>
    <message>
        <location line="+101"/>
        <source>joint %1: bind matrix is not finite and affine</source>
        <translation>Gelenk %1: Die Bindungsmatrix ist nicht endlich und affin</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>joint %1: bind matrix is singular</source>
        <translation>Gelenk %1: Die Bindungsmatrix ist singulär</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1 centres of rotation for %2 vertices</source>
        <translation>%1 Drehzentren für %2 Eckpunkte</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>vertex %1: centre of rotation is not finite</source>
        <translation>Eckpunkt %1: Das Drehzentrum ist nicht endlich</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>%1 joint matrices for a binding of %2 joints</source>
        <translation>%1 Gelenkmatrizen für eine Bindung von %2 Gelenken</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>joint %1: world matrix is not finite and affine</source>
        <translation>Gelenk %1: Die Weltmatrix ist nicht endlich und affin</translation>
    </message>
    <message>
        <location filename="../libs/rig/src/weight_paint.cpp" line="+126"/>
        <source>paint weights: %1</source>
        <translation>Gewichte malen: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>paint weights: joint %1 is past the %2 joints</source>
        <translation>Gewichte malen: Gelenk %1 liegt hinter den %2 Gelenken</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>paint weights: the value is not in [0, 1]</source>
        <translation>Gewichte malen: Der Wert liegt nicht in [0, 1]</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>paint weights: the opacity is not in [0, 1]</source>
        <translation>Gewichte malen: Die Deckkraft liegt nicht in [0, 1]</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>paint weights: the neighbours are of another mesh</source>
        <translation>Gewichte malen: Die Nachbarn gehören zu einem anderen Netz</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>paint weights: vertex %1 is past the %2 vertices</source>
        <translation>Gewichte malen: Eckpunkt %1 liegt hinter den %2 Eckpunkten</translation>
    </message>
</context>
<context>
    <name>fourveo::session::DocumentSession</name>
    <message>
        <location filename="../libs/session/src/document_session.cpp" line="+131"/>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>The scene has no file yet: choose one with Save As.</source>
        <translation>Die Szene hat noch keine Datei: Wählen Sie eine mit „Speichern unter“.</translation>
    </message>
    <message>
        <location line="+73"/>
        <source>%1: cannot create the recovery folder</source>
        <translation>%1: Der Wiederherstellungsordner kann nicht erstellt werden</translation>
    </message>
</context>
<context>
    <name>fourveo::session::SequenceExportJob</name>
    <message>
        <location filename="../libs/session/src/sequence_export_job.cpp" line="+39"/>
        <source>frame %1: %2</source>
        <translation>Bild %1: %2</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>material library: %1</source>
        <translation>Materialbibliothek: %1</translation>
    </message>
</context>
<context>
    <name>fourveo::studio::MainWindow</name>
    <message>
        <location filename="../app/studio/src/main_window.cpp" line="+121"/>
        <source>Outliner</source>
        <translation>Outliner</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Attribute Editor</source>
        <translation>Attribut-Editor</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&lt;opened&gt;</source>
        <translation>&lt;geöffnet&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Undo History</source>
        <translation>Rückgängig-Verlauf</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Graph Editor</source>
        <translation>Kurveneditor</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Timeline</source>
        <translation>Zeitleiste</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>&amp;Auto Key</source>
        <translation>&amp;Automatisch schlüsseln</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Edits key the animated channels they change at the current frame</source>
        <translation>Änderungen setzen Keys auf die animierten Kanäle, die sie am aktuellen Frame ändern</translation>
    </message>
    <message>
        <location line="-15"/>
        <location line="+54"/>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location line="-60"/>
        <source>Script Editor</source>
        <translation>Skript-Editor</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Running a script (Esc stops it)</source>
        <translation>Ein Skript läuft (Esc hält es an)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Component Editor</source>
        <translation>Komponenten-Editor</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Tool Settings</source>
        <translation>Werkzeugeinstellungen</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Autosave failed: %1</source>
        <translation>Automatisches Speichern fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+118"/>
        <location line="+568"/>
        <source>Viewport %1</source>
        <translation>Ansichtsfenster %1</translation>
    </message>
    <message>
        <location line="-496"/>
        <source>Tools</source>
        <translation>Werkzeuge</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Select (Q)</source>
        <translation>Auswählen (Q)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move (W)</source>
        <translation>Verschieben (W)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rotate (E)</source>
        <translation>Drehen (E)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scale (R)</source>
        <translation>Skalieren (R)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Move Axis:</source>
        <translation>Verschiebeachsen:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Object</source>
        <translation>Objekt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>World</source>
        <translation>Welt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The move tool&apos;s axes: the object&apos;s own, or the world&apos;s (W held + click in a viewport)</source>
        <translation>Die Achsen des Verschiebewerkzeugs: die eigenen des Objekts oder die der Welt (W gedrückt + Klick in einem Ansichtsfenster)</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;New</source>
        <translation>&amp;Neu</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Open...</source>
        <translation>Ö&amp;ffnen...</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+606"/>
        <source>Open Scene</source>
        <translation>Szene öffnen</translation>
    </message>
    <message>
        <location line="-605"/>
        <location line="+627"/>
        <source>Fourveo scenes (*.fourveo)</source>
        <translation>Fourveo-Szenen (*.fourveo)</translation>
    </message>
    <message>
        <location line="-621"/>
        <source>Open &amp;Recent</source>
        <translation>Zuletzt &amp;geöffnet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save &amp;As...</source>
        <translation>Speichern &amp;unter...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Import</source>
        <translation>&amp;Importieren</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+558"/>
        <location line="+9"/>
        <source>Import</source>
        <translation>Importieren</translation>
    </message>
    <message>
        <location line="-560"/>
        <source>&amp;Export...</source>
        <translation>&amp;Exportieren...</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Select &amp;All</source>
        <translation>&amp;Alles auswählen</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Select &amp;Vertices</source>
        <translation>&amp;Eckpunkte auswählen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Clicks and drags in the viewports select vertices of the 4D shapes&apos; cross-sections</source>
        <translation>Klicks und Ziehen in den Ansichtsfenstern wählen Eckpunkte der Querschnitte der 4D-Formen aus</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Object / Vertex &amp;Selection</source>
        <translation>Objekt- / Eckpunkt-&amp;Auswahl</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;Preferences...</source>
        <translation>&amp;Einstellungen...</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Create</source>
        <translation>&amp;Erstellen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Create</source>
        <translation>Erstellen</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>4D &amp;Camera</source>
        <translation>4D-&amp;Kamera</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Group</source>
        <comment>Create menu: a new, empty group node</comment>
        <translation>&amp;Gruppe</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Joint Tool</source>
        <translation>&amp;Gelenkwerkzeug</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Each click in a viewport places a joint on its hyperplane, under the one before; Enter or Esc ends the chain</source>
        <translation>Jeder Klick in ein Ansichtsfenster setzt ein Gelenk auf dessen Hyperebene, unter das vorige; Eingabe oder Esc beendet die Kette</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>3D &amp;Object from File...</source>
        <translation>3D-&amp;Objekt aus Datei...</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+8"/>
        <source>Import 3D Object</source>
        <translation>3D-Objekt importieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: no importer reads this file type</source>
        <translation>%1: Kein Importer liest diesen Dateityp</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Adds a 3D prop (a triangle mesh) to the 3D world</source>
        <translation>Fügt der 3D-Welt ein 3D-Requisit (ein Dreiecksnetz) hinzu</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>4D Shape from &amp;3D...</source>
        <translation>4D-Form aus &amp;3D...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Created %1</source>
        <translation>%1 erstellt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Makes a 4D solid from a closed 3D mesh: prism, pyramid, spin or product with a circle</source>
        <translation>Erzeugt einen 4D-Körper aus einem geschlossenen 3D-Netz: Prisma, Pyramide, Rotation oder Produkt mit einem Kreis</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Animate</source>
        <translation>A&amp;nimieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Set Key</source>
        <translation>Schlüssel &amp;setzen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Keys the selected nodes&apos; transform at the current frame</source>
        <translation>Setzt am aktuellen Bild Schlüssel auf die Transformation der ausgewählten Knoten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Set Key on Selected &amp;Channels</source>
        <translation>Schlüssel auf ausgewählte &amp;Kanäle setzen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Keys the channels selected in the attribute editor</source>
        <translation>Setzt Schlüssel auf die im Attribut-Editor ausgewählten Kanäle</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Delete Keys</source>
        <translation>Schlüssel &amp;löschen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Deletes the selected nodes&apos; keys at the current frame</source>
        <translation>Löscht am aktuellen Bild die Schlüssel der ausgewählten Knoten</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Euler Filter</source>
        <translation>&amp;Euler-Filter</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Joint Tool: the chain is done</source>
        <translation>Gelenkwerkzeug: Die Kette ist fertig</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Bound %1 with bone heat weights</source>
        <translation>%1 mit Gewichten durch Knochenwärme gebunden</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;Normalize Weights</source>
        <translation>Gewichte &amp;normalisieren</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Rescales the weights of the selected vertices (or of the whole skin) to sum 1</source>
        <translation>Skaliert die Gewichte der ausgewählten Eckpunkte (oder der ganzen Skin) so, dass sie zusammen 1 ergeben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>P&amp;rune Small Weights...</source>
        <translation>Kleine Gewichte ent&amp;fernen...</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Drops the weights below a threshold and renormalises</source>
        <translation>Entfernt die Gewichte unter einer Schwelle und normalisiert neu</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Mirror Skin Weights...</source>
        <translation>Skin-Gewichte &amp;spiegeln...</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Copies the weights of one side of a hyperplane onto the other, each joint taking its twin</source>
        <translation>Kopiert die Gewichte einer Seite einer Hyperebene auf die andere, jedes Gelenk übernimmt sein Gegenstück</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Skin</source>
        <translation>&amp;Skin</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Bind Skin</source>
        <translation>Skin &amp;binden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Binds the selected 4D shape to the selected joints and the joints below them, with automatic (bone heat) weights</source>
        <translation>Bindet die ausgewählte 4D-Form an die ausgewählten Gelenke und die Gelenke darunter, mit automatischen Gewichten (Knochenwärme)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Bind Skin &amp;Options...</source>
        <translation>&amp;Optionen für Skin binden...</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>The skinning method and the most joints a vertex follows, then Bind Skin</source>
        <translation>Die Skinning-Methode und die meisten Gelenke, denen ein Eckpunkt folgt, dann Skin binden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Unbind Skin</source>
        <translation>Skin &amp;lösen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Removes the skin of the selected 4D shapes (or of the shapes the selected joints move): they show their rest shape again</source>
        <translation>Entfernt die Skin der ausgewählten 4D-Formen (oder der Formen, die die ausgewählten Gelenke bewegen): Sie zeigen wieder ihre Ruheform</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Go to Bind &amp;Pose</source>
        <translation>Zur Bindungs&amp;pose</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Puts the joints of the selected skins back as they were at Bind Skin</source>
        <translation>Setzt die Gelenke der ausgewählten Skins zurück, wie sie beim Binden der Skin waren</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Create &amp;IK Handle</source>
        <translation>&amp;IK-Griff erstellen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Click the start joint, then the end joint two bones below it (or select both first): the chain follows the handle</source>
        <translation>Klicken Sie auf das Startgelenk, dann auf das Endgelenk zwei Knochen darunter (oder wählen Sie zuerst beide aus): Die Kette folgt dem Griff</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Create IK Handle: no handle made</source>
        <translation>IK-Griff erstellen: Kein Griff erstellt</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Paint Skin &amp;Weights Tool</source>
        <translation>Werkzeug Skin-&amp;Gewichte malen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Paints the selected skinned shape&apos;s weights with a brush on its cross-section (Tool Settings: the joint, operation, value, radius)</source>
        <translation>Malt die Gewichte der ausgewählten gebundenen Form mit einem Pinsel auf ihrem Querschnitt (Werkzeugeinstellungen: Gelenk, Operation, Wert, Radius)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Display &amp;Mode</source>
        <translation>An&amp;zeigemodus</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Slice</source>
        <translation>Schnitt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Projection</source>
        <translation>Projektion</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Both</source>
        <translation>Beides</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>As set per shape</source>
        <translation>Wie je Form eingestellt</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;New Viewport</source>
        <translation>&amp;Neues Ansichtsfenster</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Projected &amp;Markers</source>
        <translation>Projizierte &amp;Markierungen</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Grid</source>
        <translation>&amp;Raster</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Frame &amp;Selected</source>
        <translation>Au&amp;swahl einpassen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Frame &amp;All</source>
        <translation>&amp;Alles einpassen</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Windows</source>
        <translation>&amp;Fenster</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Reset Layout</source>
        <translation>&amp;Layout zurücksetzen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Plug-in Manager...</source>
        <translation>&amp;Plug-in-Manager...</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;User Guide</source>
        <translation>Benutzer&amp;handbuch</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>User Guide</source>
        <translation>Benutzerhandbuch</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>No program could open %1</source>
        <translation>Kein Programm konnte %1 öffnen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;About Fourveo</source>
        <translation>Ü&amp;ber Fourveo</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About Fourveo</source>
        <translation>Über Fourveo</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;Fourveo %1&lt;/b&gt;&lt;p&gt;A studio for animating objects in four spatial dimensions.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Fourveo %1&lt;/b&gt;&lt;p&gt;Ein Studio zum Animieren von Objekten in vier räumlichen Dimensionen.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Viewport: %1</source>
        <translation>Ansicht: %1</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>&amp;Clear Recent Files</source>
        <translation>Liste &amp;leeren</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Imported %1</source>
        <translation>%1 importiert</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+16"/>
        <source>Save Scene</source>
        <translation>Szene speichern</translation>
    </message>
    <message>
        <location line="-13"/>
        <location line="+16"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location line="-11"/>
        <source>Save Scene As</source>
        <translation>Szene speichern unter</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>The language changes at the next start.</source>
        <translation>Die Sprache ändert sich beim nächsten Start.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>an untitled scene</source>
        <translation>einer unbenannten Szene</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Recover Unsaved Changes</source>
        <translation>Ungespeicherte Änderungen wiederherstellen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fourveo did not exit cleanly. Unsaved changes to %1 were autosaved at %2. Recover them?</source>
        <translation>Fourveo wurde nicht ordnungsgemäß beendet. Ungespeicherte Änderungen an %1 wurden am %2 automatisch gespeichert. Sollen sie wiederhergestellt werden?</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Recovered the changes autosaved at %1</source>
        <translation>Die am %1 automatisch gespeicherten Änderungen wurden wiederhergestellt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Recovery Failed</source>
        <translation>Wiederherstellung fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Unsaved Changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 has unsaved changes. Save them?</source>
        <translation>%1 enthält ungespeicherte Änderungen. Sollen sie gespeichert werden?</translation>
    </message>
</context>
<context>
    <name>fourveo::studio::PaintWeightsController</name>
    <message>
        <location filename="../app/studio/src/paint_weights_controller.cpp" line="+30"/>
        <source>Paint Skin Weights: done</source>
        <translation>Skin-Gewichte malen: fertig</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::BindSkinOptionsDialog</name>
    <message>
        <location filename="../libs/ui/src/rigging.cpp" line="+292"/>
        <source>Bind Skin Options</source>
        <translation>Optionen für Skin binden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Linear (classic linear)</source>
        <translation>Linear (klassisch linear)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Rotor blend (dual quaternion)</source>
        <translation>Rotor-Überblendung (duale Quaternionen)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How the joints&apos; movements blend at a vertex: linear blends the matrices (volume may shrink at bends), rotor blend the rotations</source>
        <translation>Wie sich die Bewegungen der Gelenke an einem Eckpunkt mischen: linear mischt die Matrizen (an Knicken kann Volumen schwinden), die Rotor-Überblendung die Drehungen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The most joints a vertex follows</source>
        <translation>Die meisten Gelenke, denen ein Eckpunkt folgt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Skinning &amp;method:</source>
        <translation>Skinning-&amp;Methode:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max &amp;influences:</source>
        <translation>Max. &amp;Einflüsse:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Bind Skin</source>
        <translation>Skin binden</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::ChannelBox</name>
    <message>
        <location filename="../libs/ui/src/channel_box.cpp" line="+265"/>
        <source>Color</source>
        <translation>Farbe</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>Slice</source>
        <translation>Schnitt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Projection</source>
        <translation>Projektion</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Both</source>
        <translation>Beides</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Hidden</source>
        <translation>Verborgen</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Pick the display colour</source>
        <translation>Anzeigefarbe auswählen</translation>
    </message>
    <message numerus="yes">
        <location line="+17"/>
        <source>and %n more</source>
        <translation>
            <numerusform>und %n weiterer</numerusform>
            <numerusform>und %n weitere</numerusform>
        </translation>
    </message>
    <message>
        <location line="+181"/>
        <source>%1: &quot;%2&quot; is not a valid value</source>
        <translation>%1: „%2“ ist kein gültiger Wert</translation>
    </message>
    <message>
        <location line="+215"/>
        <source>No selection</source>
        <translation>Keine Auswahl</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>Set Key</source>
        <translation>Schlüssel setzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+7"/>
        <source>Delete Key</source>
        <translation>Schlüssel löschen</translation>
    </message>
    <message>
        <location line="-6"/>
        <location line="+8"/>
        <source>Break Connection</source>
        <translation>Verbindung trennen</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>Lock Selected</source>
        <translation>Ausgewählte sperren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unlock Selected</source>
        <translation>Ausgewählte entsperren</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::Channels</name>
    <message>
        <location filename="../libs/ui/src/channel_style.cpp" line="+13"/>
        <source>Translate X</source>
        <translation>Verschieben X</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Translate Y</source>
        <translation>Verschieben Y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Translate Z</source>
        <translation>Verschieben Z</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Translate W</source>
        <translation>Verschieben W</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rotate XY</source>
        <translation>Drehen XY</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rotate XZ</source>
        <translation>Drehen XZ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rotate XW</source>
        <translation>Drehen XW</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rotate YZ</source>
        <translation>Drehen YZ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rotate YW</source>
        <translation>Drehen YW</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rotate ZW</source>
        <translation>Drehen ZW</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scale X</source>
        <translation>Skalieren X</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scale Y</source>
        <translation>Skalieren Y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scale Z</source>
        <translation>Skalieren Z</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scale W</source>
        <translation>Skalieren W</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shear XY</source>
        <translation>Scheren XY</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shear XZ</source>
        <translation>Scheren XZ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shear XW</source>
        <translation>Scheren XW</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shear YZ</source>
        <translation>Scheren YZ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shear YW</source>
        <translation>Scheren YW</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shear ZW</source>
        <translation>Scheren ZW</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Visibility</source>
        <translation>Sichtbarkeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Color R</source>
        <translation>Farbe R</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Color G</source>
        <translation>Farbe G</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Color B</source>
        <translation>Farbe B</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Color A</source>
        <translation>Farbe A</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Display Mode</source>
        <translation>Anzeigemodus</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Projected Marker</source>
        <translation>Projizierte Markierung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eye Distance</source>
        <translation>Augenabstand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pole Vector X</source>
        <translation>Polvektor X</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pole Vector Y</source>
        <translation>Polvektor Y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pole Vector Z</source>
        <translation>Polvektor Z</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pole Vector W</source>
        <translation>Polvektor W</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>IK Blend</source>
        <translation>IK-Überblendung</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::ComponentEditor</name>
    <message>
        <location filename="../libs/ui/src/component_editor.cpp" line="+114"/>
        <source>%1 has no skin: bind it to joints first (Skin &gt; Bind Skin)</source>
        <translation>%1 hat keine Skin: Binden Sie sie zuerst an Gelenke (Skin &gt; Skin binden)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Select vertices of a skinned 4D shape (F9 in a viewport, then click or drag on its cross-section)</source>
        <translation>Wählen Sie Eckpunkte einer gebundenen 4D-Form aus (F9 in einem Ansichtsfenster, dann auf ihren Querschnitt klicken oder ziehen)</translation>
    </message>
    <message numerus="yes">
        <location line="+9"/>
        <source>%1: %n selected vertices; a weight typed in rescales the vertex&apos;s other weights so they sum to 1</source>
        <translation>
            <numerusform>%1: %n ausgewählter Eckpunkt; ein eingegebenes Gewicht skaliert die anderen Gewichte des Eckpunkts, sodass sie zusammen 1 ergeben</numerusform>
            <numerusform>%1: %n ausgewählte Eckpunkte; ein eingegebenes Gewicht skaliert die anderen Gewichte des Eckpunkts, sodass sie zusammen 1 ergeben</numerusform>
        </translation>
    </message>
    <message>
        <location line="+30"/>
        <source>%1 of %2: %3</source>
        <translation>%1 von %2: %3</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Component Editor: not a number</source>
        <translation>Komponenten-Editor: keine Zahl</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::ExportDialog</name>
    <message>
        <location filename="../libs/ui/src/export_dialog.cpp" line="+99"/>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Export To</source>
        <translation>Exportieren nach</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>As set per shape</source>
        <translation>Wie je Form eingestellt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Slice</source>
        <translation>Schnitt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Projection</source>
        <translation>Projektion</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Projection with slice</source>
        <translation>Projektion mit Schnitt</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Start frame</source>
        <translation>Startbild</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>End frame</source>
        <translation>Endbild</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Every</source>
        <translation>Schrittweite</translation>
    </message>
    <message>
        <location line="-6"/>
        <location line="+71"/>
        <source>Files (#### is the frame)</source>
        <translation>Dateien (#### ist die Bildnummer)</translation>
    </message>
    <message>
        <location line="-63"/>
        <source>Geometry</source>
        <translation>Geometrie</translation>
    </message>
    <message>
        <location line="-7"/>
        <location line="+71"/>
        <source>Frames at once</source>
        <translation>Bilder gleichzeitig</translation>
    </message>
    <message>
        <location line="-128"/>
        <location line="+76"/>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <location line="-56"/>
        <source>OBJ sequence (one .obj per frame)</source>
        <translation>OBJ-Sequenz (eine .obj je Bild)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>USD (single .usda file)</source>
        <translation>USD (eine einzige .usda-Datei)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>An OBJ sequence writes one file per frame with a shared .mtl; USD writes one .usda whose meshes are sampled at every frame.</source>
        <translation>Eine OBJ-Sequenz schreibt eine Datei je Bild mit einer gemeinsamen .mtl; USD schreibt eine einzige .usda, deren Meshes in jedem Bild abgetastet sind.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>OBJ sequence (*.obj)</source>
        <translation>OBJ-Sequenz (*.obj)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>USD ASCII (*.usda)</source>
        <translation>USD ASCII (*.usda)</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>File type</source>
        <translation>Dateityp</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Cancel Export</source>
        <translation>Export abbrechen</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frame %1 of %2 not saved</source>
        <translation>Bild %1 von %2 nicht gespeichert</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Sampled frame %1 of %2</source>
        <translation>Bild %1 von %2 abgetastet</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Threads per frame</source>
        <translation>Threads je Bild</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many threads compute each frame&apos;s meshes: more is faster on more processor cores.</source>
        <translation>Wie viele Threads die Netze jedes Bildes berechnen: mehr ist schneller auf mehr Prozessorkernen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How many frames are computed and written at the same time (one thread each): more is faster on more processor cores.</source>
        <translation>Wie viele Bilder gleichzeitig berechnet und geschrieben werden (je ein Thread): mehr ist schneller auf mehr Prozessorkernen.</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>The file name must end in .obj.</source>
        <translation>Der Dateiname muss auf .obj enden.</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+49"/>
        <source>The end frame comes before the start frame.</source>
        <translation>Das Endbild liegt vor dem Startbild.</translation>
    </message>
    <message>
        <location line="-43"/>
        <source>Several frames need #### in the file name for the frame number.</source>
        <translation>Bei mehreren Bildern muss der Dateiname #### für die Bildnummer enthalten.</translation>
    </message>
    <message numerus="yes">
        <location line="+28"/>
        <source>Exporting %n frame(s)...</source>
        <translation>
            <numerusform>%n Bild wird exportiert...</numerusform>
            <numerusform>%n Bilder werden exportiert...</numerusform>
        </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The file name must end in .usda.</source>
        <translation>Der Dateiname muss auf .usda enden.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 is a folder; give the name of the .usda file.</source>
        <translation>%1 ist ein Ordner; geben Sie den Namen der .usda-Datei an.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1: cannot create the folder.</source>
        <translation>%1: Der Ordner kann nicht angelegt werden.</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Cancelled: no file written.</source>
        <translation>Abgebrochen: keine Datei geschrieben.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Cancelled: %1 of %2 frames written, no partial file left.</source>
        <translation>Abgebrochen: %1 von %2 Bildern geschrieben, keine unvollständige Datei zurückgelassen.</translation>
    </message>
    <message>
        <location line="-8"/>
        <location line="+12"/>
        <source>Exported %1 of %2 frames to %3.</source>
        <translation>%1 von %2 Bildern nach %3 exportiert.</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::GraphEditor</name>
    <message>
        <location filename="../libs/ui/src/graph_editor.cpp" line="+57"/>
        <source>Animated channels of the selection: select some to show only those, uncheck one to hide its curve</source>
        <translation>Animierte Kanäle der Auswahl: einige auswählen, um nur diese zu zeigen, einen abwählen, um seine Kurve auszublenden</translation>
    </message>
    <message>
        <location line="+13"/>
        <location filename="../libs/ui/src/graph_editor_canvas.cpp" line="+549"/>
        <source>Tangents</source>
        <translation>Tangenten</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The tangent type of the selected keys</source>
        <translation>Der Tangententyp der ausgewählten Schlüssel</translation>
    </message>
    <message>
        <location line="+5"/>
        <location filename="../libs/ui/src/graph_editor_canvas.cpp" line="+7"/>
        <source>Pre Infinity</source>
        <translation>Vor-Unendlich</translation>
    </message>
    <message>
        <location line="+0"/>
        <location filename="../libs/ui/src/graph_editor_canvas.cpp" line="+2"/>
        <source>Post Infinity</source>
        <translation>Nach-Unendlich</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>What the selected keys&apos; curves do before their first key</source>
        <translation>Verhalten der Kurven der ausgewählten Schlüssel vor ihrem ersten Schlüssel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>What the selected keys&apos; curves do after their last key</source>
        <translation>Verhalten der Kurven der ausgewählten Schlüssel nach ihrem letzten Schlüssel</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The frame of the selected keys (when they share one)</source>
        <translation>Das Bild der ausgewählten Schlüssel (wenn sie auf demselben liegen)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The value of the selected keys (when they share one)</source>
        <translation>Der Wert der ausgewählten Schlüssel (wenn sie denselben haben)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Frame</source>
        <translation>Bild</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <location line="+65"/>
        <source>Auto</source>
        <translation>Automatisch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Clamped auto tangents: smooth, never overshooting the keys</source>
        <translation>Begrenzte automatische Tangenten: glatt, ohne über die Schlüssel hinauszuschießen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Spline</source>
        <translation>Spline</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Spline tangents: the slope of the neighbouring keys</source>
        <translation>Spline-Tangenten: die Steigung der benachbarten Schlüssel</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+24"/>
        <source>Linear</source>
        <translation>Linear</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>Linear tangents: straight to the neighbouring keys</source>
        <translation>Lineare Tangenten: gerade zu den benachbarten Schlüsseln</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flat</source>
        <translation>Flach</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Flat tangents: zero slope</source>
        <translation>Flache Tangenten: Steigung null</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stepped</source>
        <translation>Gestuft</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stepped: hold the key&apos;s value until the next key</source>
        <translation>Gestuft: den Wert des Schlüssels bis zum nächsten Schlüssel halten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stepped Next</source>
        <translation>Gestuft (nächster)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stepped next: jump to the next key&apos;s value right after the key</source>
        <translation>Gestuft (nächster): direkt nach dem Schlüssel auf den Wert des nächsten Schlüssels springen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fixed</source>
        <translation>Fest</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fixed tangents: keep their vectors when keys change</source>
        <translation>Feste Tangenten: behalten ihre Vektoren, wenn sich Schlüssel ändern</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Constant</source>
        <translation>Konstant</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cycle</source>
        <translation>Zyklus</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cycle with Offset</source>
        <translation>Zyklus mit Versatz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Oscillate</source>
        <translation>Oszillieren</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+389"/>
        <source>Break Tangents</source>
        <translation>Tangenten brechen</translation>
    </message>
    <message>
        <location line="-388"/>
        <source>The selected keys&apos; in and out handles move on their own</source>
        <translation>Die Ein- und Ausgangsgriffe der ausgewählten Schlüssel bewegen sich einzeln</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+386"/>
        <source>Unify Tangents</source>
        <translation>Tangenten vereinen</translation>
    </message>
    <message>
        <location line="-384"/>
        <source>The selected keys&apos; in and out handles point one way and turn together</source>
        <translation>Die Ein- und Ausgangsgriffe der ausgewählten Schlüssel zeigen in eine Richtung und drehen sich gemeinsam</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Weighted</source>
        <translation>Gewichtet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Weighted tangents on the selected keys&apos; curves: handle lengths shape the curve</source>
        <translation>Gewichtete Tangenten auf den Kurven der ausgewählten Schlüssel: Die Länge der Anfasser formt die Kurve</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Normalise</source>
        <translation>Normalisieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show every curve&apos;s key values as -1 to 1</source>
        <translation>Schlüsselwerte jeder Kurve im Bereich -1 bis 1 anzeigen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Frame All</source>
        <translation>Alles einpassen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Frame all shown curves (%1)</source>
        <translation>Alle gezeigten Kurven einpassen (%1)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Frame the selected keys (%1)</source>
        <translation>Ausgewählte Schlüssel einpassen (%1)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Delete the selected keys (%1)</source>
        <translation>Ausgewählte Schlüssel löschen (%1)</translation>
    </message>
    <message>
        <location line="-10"/>
        <source>Frame Selected</source>
        <translation>Auswahl einpassen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Snap</source>
        <translation>Einrasten</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Moved keys land on whole frames</source>
        <translation>Verschobene Schlüssel rasten auf ganzen Bildern ein</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delete Keys</source>
        <translation>Schlüssel löschen</translation>
    </message>
    <message>
        <location line="+332"/>
        <source>The graph editor could not make that change: %1</source>
        <translation>Der Kurveneditor konnte diese Änderung nicht vornehmen: %1</translation>
    </message>
    <message>
        <location filename="../libs/ui/src/graph_editor_canvas.cpp" line="-356"/>
        <source>Select animated nodes to see their curves here</source>
        <translation>Wählen Sie animierte Knoten aus, um hier ihre Kurven zu sehen</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::IkHandleTool</name>
    <message>
        <location filename="../libs/ui/src/ik_handle_tool.cpp" line="+81"/>
        <source>Create IK Handle: %1 and %2 are not a two-bone chain (select a joint and the joint two bones below it)</source>
        <translation>IK-Griff erstellen: %1 und %2 sind keine Kette aus zwei Knochen (wählen Sie ein Gelenk und das Gelenk zwei Knochen darunter aus)</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Create IK Handle: %1 is not two bones below %2 (or above it); click a start joint again</source>
        <translation>IK-Griff erstellen: %1 liegt nicht zwei Knochen unter %2 (oder darüber); klicken Sie erneut auf ein Startgelenk</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Create IK Handle: %1</source>
        <translation>IK-Griff erstellen: %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Created %1 on %2 → %3: move it with the move tool (W) to pull the chain</source>
        <translation>%1 auf %2 → %3 erstellt: Verschieben Sie ihn mit dem Verschiebewerkzeug (W), um die Kette zu ziehen</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Create IK Handle: click the start joint of the chain</source>
        <translation>IK-Griff erstellen: Klicken Sie auf das Startgelenk der Kette</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Create IK Handle: start joint %1; click the end joint two bones below it</source>
        <translation>IK-Griff erstellen: Startgelenk %1; klicken Sie auf das Endgelenk zwei Knochen darunter</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::JointTool</name>
    <message>
        <location filename="../libs/ui/src/rigging.cpp" line="-194"/>
        <source>Joint Tool: the tool is not active</source>
        <translation>Gelenkwerkzeug: Das Werkzeug ist nicht aktiv</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Joint Tool: the point is not finite</source>
        <translation>Gelenkwerkzeug: Der Punkt ist nicht endlich</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Joint Tool: %1 cannot be inverted (scaled to 0?)</source>
        <translation>Gelenkwerkzeug: %1 kann nicht invertiert werden (auf 0 skaliert?)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Joint Tool</source>
        <translation>Gelenkwerkzeug</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Joint Tool: %1</source>
        <translation>Gelenkwerkzeug: %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Joint Tool: click in a viewport to place the first joint on its hyperplane (Enter or Esc ends the chain)</source>
        <translation>Gelenkwerkzeug: In ein Ansichtsfenster klicken, um das erste Gelenk auf dessen Hyperebene zu setzen (Eingabe oder Esc beendet die Kette)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Joint Tool: %1 placed; click to place the next joint under it (Enter or Esc ends the chain, Ctrl+Z takes the last joint back)</source>
        <translation>Gelenkwerkzeug: %1 gesetzt; klicken, um das nächste Gelenk darunter zu setzen (Eingabe oder Esc beendet die Kette, Strg+Z nimmt das letzte Gelenk zurück)</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::Make4dDialog</name>
    <message>
        <location filename="../libs/ui/src/make_4d_dialog.cpp" line="+65"/>
        <source>4D Shape from 3D</source>
        <translation>4D-Form aus 3D</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>3D &amp;object</source>
        <translation>3D-&amp;Objekt</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>3D mesh &amp;file</source>
        <translation>3D-Netz-&amp;Datei</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Operator</source>
        <translation>Operator</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Create</source>
        <translation>Erstellen</translation>
    </message>
    <message>
        <location line="+89"/>
        <source>3D Mesh</source>
        <translation>3D-Netz</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Choose an operator.</source>
        <translation>Wählen Sie einen Operator.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The 3D object is no longer in the scene.</source>
        <translation>Das 3D-Objekt ist nicht mehr in der Szene.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Choose a 3D mesh file.</source>
        <translation>Wählen Sie eine 3D-Netz-Datei.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: no importer reads this file as a 3D mesh</source>
        <translation>%1: kein Importer liest diese Datei als 3D-Netz</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::MeshFiles</name>
    <message>
        <location filename="../libs/ui/src/mesh_files.cpp" line="+17"/>
        <source>3D meshes (%1)</source>
        <translation>3D-Netze (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>4D meshes (%1)</source>
        <translation>4D-Netze (%1)</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::MirrorWeightsDialog</name>
    <message>
        <location filename="../libs/ui/src/skin_weight_tools.cpp" line="+158"/>
        <source>Mirror Skin Weights Options</source>
        <translation>Optionen für Skin-Gewichte spiegeln</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>x = 0 (the yzw hyperplane)</source>
        <translation>x = 0 (die yzw-Hyperebene)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>y = 0 (the xzw hyperplane)</source>
        <translation>y = 0 (die xzw-Hyperebene)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>z = 0 (the xyw hyperplane)</source>
        <translation>z = 0 (die xyw-Hyperebene)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>w = 0 (the xyz hyperplane)</source>
        <translation>w = 0 (die xyz-Hyperebene)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The world hyperplane of the bind pose the weights are mirrored across; each joint takes its twin across it</source>
        <translation>Die Welt-Hyperebene der Bindungspose, an der die Gewichte gespiegelt werden; jedes Gelenk übernimmt sein Gegenstück jenseits davon</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Mirror &amp;across:</source>
        <translation>Spiegeln &amp;an:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Direction:</source>
        <translation>&amp;Richtung:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Mirror</source>
        <translation>Spiegeln</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Positive to negative (+%1 to -%1)</source>
        <translation>Positiv nach negativ (+%1 nach -%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Negative to positive (-%1 to +%1)</source>
        <translation>Negativ nach positiv (-%1 nach +%1)</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::NodeEditActions</name>
    <message>
        <location filename="../libs/ui/src/node_edit_actions.cpp" line="+18"/>
        <source>&amp;Delete</source>
        <translation>&amp;Löschen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>D&amp;uplicate</source>
        <translation>&amp;Duplizieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Group</source>
        <translation>&amp;Gruppieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>U&amp;ngroup</source>
        <translation>Gruppierung auf&amp;heben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Hide</source>
        <translation>&amp;Ausblenden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Show</source>
        <translation>&amp;Einblenden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Hide / Show Selection</source>
        <translation>Auswahl aus-/ein&amp;blenden</translation>
    </message>
    <message>
        <location line="+65"/>
        <source>Cannot delete: %1</source>
        <translation>Löschen nicht möglich: %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Cannot duplicate: %1</source>
        <translation>Duplizieren nicht möglich: %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Cannot group: %1</source>
        <translation>Gruppieren nicht möglich: %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Cannot ungroup: %1</source>
        <translation>Gruppierung aufheben nicht möglich: %1</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Cannot change the visibility: %1</source>
        <translation>Sichtbarkeit kann nicht geändert werden: %1</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::OutlinerModel</name>
    <message>
        <location filename="../libs/ui/src/outliner_model.cpp" line="+40"/>
        <source>Group</source>
        <translation>Gruppe</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>4D Shape</source>
        <translation>4D-Form</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>3D Object</source>
        <translation>3D-Objekt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>4D Camera</source>
        <translation>4D-Kamera</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Joint</source>
        <translation>Gelenk</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>IK Handle</source>
        <translation>IK-Griff</translation>
    </message>
    <message>
        <location line="+252"/>
        <source>Cannot change the visibility: %1</source>
        <translation>Sichtbarkeit kann nicht geändert werden: %1</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>%1 [skin]</source>
        <translation>%1 [Skin]</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>rotor blend</source>
        <translation>Rotor-Überblendung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>linear</source>
        <translation>linear</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>4D Shape, skinned to 1 joint (%1)</source>
        <translation>4D-Form, an 1 Gelenk gebunden (%1)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>4D Shape, skinned to %1 joints (%2)</source>
        <translation>4D-Form, an %1 Gelenke gebunden (%2)</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>A node needs a name.</source>
        <translation>Ein Knoten braucht einen Namen.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cannot rename: %1</source>
        <translation>Umbenennen nicht möglich: %1</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location line="+123"/>
        <location line="+20"/>
        <source>Cannot move: %1</source>
        <translation>Verschieben nicht möglich: %1</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>Parent</source>
        <translation>Unterordnen</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::OutlinerPanel</name>
    <message>
        <location filename="../libs/ui/src/outliner_panel.cpp" line="+84"/>
        <source>Rename</source>
        <translation>Umbenennen</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::PaintSkinWeightsPanel</name>
    <message>
        <location filename="../libs/ui/src/paint_skin_weights_panel.cpp" line="+35"/>
        <source>Replace</source>
        <translation>Ersetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add</source>
        <translation>Hinzufügen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Smooth</source>
        <translation>Glätten</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Replace: the weight painted. Add: the weight added by each dab.</source>
        <translation>Ersetzen: das gemalte Gewicht. Hinzufügen: das Gewicht, das jeder Tupfer hinzufügt.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The brush&apos;s radius in 4D: the vertices of the cross-section&apos;s tetrahedra this close to the point under the cursor are painted.</source>
        <translation>Der Radius des Pinsels in 4D: Die Eckpunkte der Tetraeder des Querschnitts, die so nah am Punkt unter dem Mauszeiger liegen, werden bemalt.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How far each dab goes toward the value (1: all the way).</source>
        <translation>Wie weit jeder Tupfer zum Wert hin geht (1: ganz).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Paint operation:</source>
        <translation>Maloperation:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Value:</source>
        <translation>Wert:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Radius:</source>
        <translation>Radius:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Opacity:</source>
        <translation>Deckkraft:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Influences:</source>
        <translation>Einflüsse:</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Painting %1</source>
        <translation>%1 wird bemalt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select a skinned shape and choose Skin &gt; Paint Skin Weights Tool.</source>
        <translation>Wählen Sie eine gebundene Form aus und dann Skin &gt; Werkzeug Skin-Gewichte malen.</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::PaintSkinWeightsTool</name>
    <message>
        <location filename="../libs/ui/src/paint_skin_weights.cpp" line="+54"/>
        <source>Paint Skin Weights: select one skinned 4D shape (Skin &gt; Bind Skin makes one)</source>
        <translation>Skin-Gewichte malen: Wählen Sie eine gebundene 4D-Form aus (Skin &gt; Skin binden erstellt eine)</translation>
    </message>
    <message>
        <location line="+101"/>
        <source>Paint Skin Weights: the tool is not active</source>
        <translation>Skin-Gewichte malen: Das Werkzeug ist nicht aktiv</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Paint Skin Weights: the point is not finite</source>
        <translation>Skin-Gewichte malen: Der Punkt ist nicht endlich</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Paint Skin Weights: %1 has no mesh</source>
        <translation>Skin-Gewichte malen: %1 hat kein Netz</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+17"/>
        <source>Paint Skin Weights: %1</source>
        <translation>Skin-Gewichte malen: %1</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>Paint Skin Weights</source>
        <translation>Skin-Gewichte malen</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>Paint Skin Weights on %1: drag over its cross-section to paint %2 (Esc ends the tool)</source>
        <translation>Skin-Gewichte auf %1 malen: Über ihren Querschnitt ziehen, um %2 zu malen (Esc beendet das Werkzeug)</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::PluginManagerDialog</name>
    <message>
        <location filename="../libs/ui/src/plugin_manager_dialog.cpp" line="+59"/>
        <source>Plug-in Manager</source>
        <translation>Plug-in-Manager</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Load</source>
        <translation>Laden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Id</source>
        <translation>ID</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+120"/>
        <source>(unnamed)</source>
        <translation>(ohne Namen)</translation>
    </message>
    <message>
        <location line="-110"/>
        <source>This plug-in cannot load: %1</source>
        <translation>Dieses Plug-in kann nicht geladen werden: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Load this plug-in when Fourveo starts</source>
        <translation>Dieses Plug-in beim Start von Fourveo laden</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Changes take effect the next time Fourveo starts: a loaded plug-in cannot be unloaded while a scene may use its shapes.</source>
        <translation>Änderungen wirken beim nächsten Start von Fourveo: Ein geladenes Plug-in kann nicht entladen werden, solange eine Szene seine Formen verwenden könnte.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No plug-in files were found. Fourveo looks in the folders of FOURVEO_PLUGIN_PATH and in its own plug-in folder.</source>
        <translation>Es wurden keine Plug-in-Dateien gefunden. Fourveo sucht in den Ordnern von FOURVEO_PLUGIN_PATH und in seinem eigenen Plug-in-Ordner.</translation>
    </message>
    <message>
        <location line="+57"/>
        <source>Loaded</source>
        <translation>Geladen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Loaded; disabled from the next start</source>
        <translation>Geladen; ab dem nächsten Start deaktiviert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Disabled; loads at the next start</source>
        <translation>Deaktiviert; wird beim nächsten Start geladen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Disabled</source>
        <translation>Deaktiviert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Refused: %1</source>
        <translation>Abgelehnt: %1</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Version:</source>
        <translation>Version:</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 (compatible with %2 and later)</source>
        <translation>%1 (kompatibel mit %2 und neuer)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Plug-in API:</source>
        <translation>Plug-in-API:</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 to %2 (this Fourveo: %3)</source>
        <translation>%1 bis %2 (dieses Fourveo: %3)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>File:</source>
        <translation>Datei:</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>shape generators: %1</source>
        <translation>Formgeneratoren: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>importers: %1</source>
        <translation>Importer: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>exporters: %1</source>
        <translation>Exporter: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+3"/>
        <source>Provides:</source>
        <translation>Bietet:</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>nothing</source>
        <translation>nichts</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>known once it is loaded</source>
        <translation>bekannt, sobald es geladen ist</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+3"/>
        <source>Status:</source>
        <translation>Status:</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::PreferencesDialog</name>
    <message>
        <location filename="../libs/ui/src/preferences_dialog.cpp" line="+20"/>
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Maya</source>
        <translation>Maya</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Blender</source>
        <translation>Blender</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Off</source>
        <translation>Aus</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>System</source>
        <translation>System</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>English</source>
        <extracomment>The language&apos;s own name: keep it untranslated.</extracomment>
        <translation>English</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Deutsch</source>
        <extracomment>The language&apos;s own name: keep it untranslated.</extracomment>
        <translation>Deutsch</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The language applies at the next start.</source>
        <translation>Die Sprache wird beim nächsten Start übernommen.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Keymap</source>
        <translation>Tastenbelegung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Autosave every</source>
        <translation>Automatisch speichern alle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::PruneWeightsDialog</name>
    <message>
        <location filename="../libs/ui/src/skin_weight_tools.cpp" line="-51"/>
        <source>Prune Small Weights Options</source>
        <translation>Optionen für Kleine Gewichte entfernen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Weights below this go; each vertex keeps at least its heaviest joint, and its weights are rescaled to sum 1</source>
        <translation>Gewichte darunter entfallen; jeder Eckpunkt behält mindestens sein schwerstes Gelenk, und seine Gewichte werden so skaliert, dass sie zusammen 1 ergeben</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Prune &amp;below:</source>
        <translation>Entfernen &amp;unter:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Prune</source>
        <translation>Entfernen</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::RangeSlider</name>
    <message>
        <location filename="../libs/ui/src/timeline_range_slider.cpp" line="+25"/>
        <source>Playback start frame</source>
        <translation>Startbild der Wiedergabe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Playback end frame</source>
        <translation>Endbild der Wiedergabe</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Start</source>
        <translation>Anfang</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>End</source>
        <translation>Ende</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>The playback range cannot end before it starts.</source>
        <translation>Der Wiedergabebereich kann nicht vor seinem Anfang enden.</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::RigAttributeEditor</name>
    <message>
        <location filename="../libs/ui/src/channel_box_rig.cpp" line="+47"/>
        <source>Joint Orient %1</source>
        <translation>Gelenkausrichtung %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The size the joint is drawn at (a joint radius of 0.5 is the size of a projected marker)</source>
        <translation>Die Größe, in der das Gelenk gezeichnet wird (ein Gelenkradius von 0,5 ist die Größe einer projizierten Markierung)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Radius</source>
        <translation>Radius</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Influences</source>
        <translation>Einflüsse</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Linear</source>
        <translation>Linear</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Rotor blend</source>
        <translation>Rotor-Überblendung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Skinning method</source>
        <translation>Skinning-Methode</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Max influences</source>
        <translation>Max. Einflüsse</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Joint</source>
        <translation>Gelenk</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Skin</source>
        <translation>Skin</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>1 joint</source>
        <translation>1 Gelenk</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 joints</source>
        <translation>%1 Gelenke</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::Rigging</name>
    <message>
        <location filename="../libs/ui/src/rigging.cpp" line="+32"/>
        <source>Bind Skin: select the root joint of a skeleton (or some of its joints) and one 4D shape</source>
        <translation>Skin binden: Wählen Sie das Wurzelgelenk eines Skeletts (oder einige seiner Gelenke) und eine 4D-Form aus</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Computing the weights of %1 (bone heat)...</source>
        <translation>Die Gewichte von %1 werden berechnet (Knochenwärme)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bind Skin</source>
        <translation>Skin binden</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Unbind Skin: select a skinned 4D shape or a joint that moves one</source>
        <translation>Skin lösen: Wählen Sie eine gebundene 4D-Form oder ein Gelenk aus, das eine bewegt</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Unbind Skin</source>
        <translation>Skin lösen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Go to Bind Pose: select a skinned 4D shape or a joint that moves one</source>
        <translation>Zur Bindungspose: Wählen Sie eine gebundene 4D-Form oder ein Gelenk aus, das eine bewegt</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Go to Bind Pose</source>
        <translation>Zur Bindungspose</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::ScriptEditor</name>
    <message>
        <location filename="../libs/ui/src/script_editor.cpp" line="+65"/>
        <source>Python: import fourveo; scene = fourveo.scene() … Ctrl+Enter runs the selection or everything</source>
        <translation>Python: import fourveo; scene = fourveo.scene() … Strg+Eingabe führt die Auswahl oder alles aus</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Run</source>
        <translation>Ausführen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run the selection, or all of the input (Ctrl+Enter)</source>
        <translation>Die Auswahl oder die ganze Eingabe ausführen (Strg+Eingabe)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop</source>
        <translation>Anhalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Interrupt the running script (Esc)</source>
        <translation>Das laufende Skript unterbrechen (Esc)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Clear History</source>
        <translation>Verlauf leeren</translation>
    </message>
    <message>
        <location line="+93"/>
        <source>Interrupted: the scene is as it was before the script.
</source>
        <translation>Unterbrochen: die Szene ist wie vor dem Skript.
</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The script failed: the scene is as it was before it.
</source>
        <translation>Das Skript ist fehlgeschlagen: die Szene ist wie vor ihm.
</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1: %2
</source>
        <translation>%1: %2
</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::ShapeParameterEditor</name>
    <message>
        <location filename="../libs/ui/src/channel_box_shape.cpp" line="+120"/>
        <source>Shape: %1</source>
        <translation>Form: %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>No loaded plug-in provides the generator &quot;%1&quot;: the shape is not drawn, and its parameters are kept and saved as they are.</source>
        <translation>Kein geladenes Plug-in stellt den Generator „%1“ bereit: Die Form wird nicht gezeichnet, und ihre Parameter bleiben erhalten und werden unverändert gespeichert.</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::ShortcutsDialog</name>
    <message>
        <location filename="../libs/ui/src/shortcuts_dialog.cpp" line="+17"/>
        <source>Keyboard Shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Keymap: %1 (Edit &gt; Preferences)</source>
        <translation>Tastenbelegung: %1 (Bearbeiten &gt; Einstellungen)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Search actions and keys</source>
        <translation>Aktionen und Tasten suchen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Action</source>
        <translation>Aktion</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Keys</source>
        <translation>Tasten</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::SkinWeightTools</name>
    <message numerus="yes">
        <location filename="../libs/ui/src/skin_weight_tools.cpp" line="-110"/>
        <source>%n vertices of %1</source>
        <translation>
            <numerusform>%n Eckpunkt von %1</numerusform>
            <numerusform>%n Eckpunkte von %1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+26"/>
        <source>%1: select a skinned 4D shape or some of its vertices</source>
        <translation>%1: Wählen Sie eine gebundene 4D-Form oder einige ihrer Eckpunkte aus</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: select one skinned 4D shape, not %2</source>
        <translation>%1: Wählen Sie eine gebundene 4D-Form aus, nicht %2</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Normalize Weights</source>
        <translation>Gewichte normalisieren</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Normalized the weights of %1</source>
        <translation>Die Gewichte von %1 normalisiert</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Prune Small Weights</source>
        <translation>Kleine Gewichte entfernen</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Pruned the weights below %1 of %2</source>
        <translation>Die Gewichte unter %1 von %2 entfernt</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Mirror Skin Weights</source>
        <translation>Skin-Gewichte spiegeln</translation>
    </message>
    <message numerus="yes">
        <location line="+9"/>
        <source>Mirrored the weights of %n vertices of %1</source>
        <translation>
            <numerusform>Die Gewichte von %n Eckpunkt von %1 gespiegelt</numerusform>
            <numerusform>Die Gewichte von %n Eckpunkten von %1 gespiegelt</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>fourveo::ui::TimeSlider</name>
    <message>
        <location filename="../libs/ui/src/timeline_time_slider.cpp" line="+48"/>
        <source>Time slider: click or drag to change the current frame</source>
        <translation>Zeitregler: Klicken oder ziehen, um das aktuelle Bild zu ändern</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::TimelinePanel</name>
    <message>
        <location filename="../libs/ui/src/timeline_panel.cpp" line="+39"/>
        <source>Current frame</source>
        <translation>Aktuelles Bild</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Playback rate in frames per second</source>
        <translation>Wiedergaberate in Bildern pro Sekunde</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Go to Start</source>
        <translation>Zum Anfang</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Go to the start of the playback range</source>
        <translation>Zum Anfang des Wiedergabebereichs springen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Previous Key</source>
        <translation>Vorheriger Schlüssel</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Go to the previous key of the selection</source>
        <translation>Zum vorherigen Schlüssel der Auswahl springen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Step Back</source>
        <translation>Ein Bild zurück</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+92"/>
        <source>Play</source>
        <translation>Abspielen</translation>
    </message>
    <message>
        <location line="-89"/>
        <source>Step Forward</source>
        <translation>Ein Bild vor</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>Step back one frame</source>
        <translation>Ein Bild zurückgehen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Play / pause</source>
        <translation>Abspielen / Pause</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Step forward one frame</source>
        <translation>Ein Bild vor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Next Key</source>
        <translation>Nächster Schlüssel</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Go to the next key of the selection</source>
        <translation>Zum nächsten Schlüssel der Auswahl springen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Go to End</source>
        <translation>Zum Ende</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Go to the end of the playback range</source>
        <translation>Zum Ende des Wiedergabebereichs springen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Loop</source>
        <translation>Schleife</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Loop playback (off: playback stops at the range end)</source>
        <translation>Wiedergabe in Schleife (aus: Die Wiedergabe stoppt am Bereichsende)</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>FPS</source>
        <translation>fps</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The frame rate must be above 0.</source>
        <translation>Die Bildrate muss größer als 0 sein.</translation>
    </message>
</context>
<context>
    <name>fourveo::ui::keys</name>
    <message>
        <location filename="../libs/ui/src/key_text.cpp" line="+20"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source> or </source>
        <translation> oder </translation>
    </message>
</context>
<context>
    <name>fourveo::viewport::Viewport</name>
    <message>
        <location filename="../libs/viewport/src/viewport.cpp" line="+31"/>
        <source>select</source>
        <translation>auswählen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>rotate</source>
        <translation>drehen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>scale</source>
        <translation>skalieren</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>as set</source>
        <translation>wie eingestellt</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>slice</source>
        <translation>Schnitt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>projection</source>
        <translation>Projektion</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>both</source>
        <translation>beides</translation>
    </message>
    <message>
        <location line="+265"/>
        <source>persp</source>
        <translation>persp.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>parallel</source>
        <translation>parallel</translation>
    </message>
    <message>
        <location line="+24"/>
        <source> · auto-key</source>
        <translation> · automatisch schlüsseln</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> · markers off</source>
        <translation> · Markierungen aus</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Selection</source>
        <translation>Auswahl</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Tools</source>
        <translation>Werkzeuge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>4D navigation</source>
        <translation>4D-Navigation</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Display</source>
        <translation>Anzeige</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>click</source>
        <translation>Klick</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>drag</source>
        <translation>ziehen</translation>
    </message>
    <message>
        <location line="-32"/>
        <source>Tumble</source>
        <translation>Drehen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Track</source>
        <translation>Verschieben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Dolly</source>
        <translation>Heranfahren</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+7"/>
        <source>Frame the selection</source>
        <translation>Auswahl einpassen</translation>
    </message>
    <message>
        <location line="-6"/>
        <location line="+7"/>
        <source>Frame all</source>
        <translation>Alles einpassen</translation>
    </message>
    <message>
        <location line="-16"/>
        <source>MMB drag</source>
        <translation>MMT ziehen</translation>
    </message>
    <message>
        <location line="-340"/>
        <source>move</source>
        <translation>verschieben</translation>
    </message>
    <message>
        <location line="+288"/>
        <source>joint tool</source>
        <translation>Gelenkwerkzeug</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>paint skin weights</source>
        <translation>Skin-Gewichte malen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>select vertices</source>
        <translation>Eckpunkte auswählen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>world</source>
        <comment>move axis orientation</comment>
        <translation>Welt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>object</source>
        <comment>move axis orientation</comment>
        <translation>Objekt</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 · frame %2 · %3 (%4) · hyperplane w %5</source>
        <translation>%1 · Bild %2 · %3 (%4) · Hyperebene w %5</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>LMB drag</source>
        <translation>LMT ziehen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RMB drag</source>
        <translation>RMT ziehen</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+7"/>
        <source>%1, wheel</source>
        <translation>%1, Mausrad</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>Orbit</source>
        <translation>Umkreisen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pan</source>
        <translation>Schwenken</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Zoom</source>
        <translation>Zoomen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Keypad .</source>
        <translation>Ziffernblock .</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+23"/>
        <source>Click</source>
        <translation>Klick</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>Select an object (its slice, projection or marker)</source>
        <translation>Ein Objekt auswählen (seinen Schnitt, seine Projektion oder Markierung)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Add to or take from the selection</source>
        <translation>Zur Auswahl hinzufügen oder aus ihr entfernen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Click on empty space</source>
        <translation>Klick ins Leere</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Clear the selection</source>
        <translation>Auswahl aufheben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Vertex selection: click a cross-section to select a 4D vertex</source>
        <translation>Eckpunktauswahl: Auf einen Querschnitt klicken, um einen 4D-Eckpunkt auszuwählen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Object / vertex selection</source>
        <translation>Objekt- / Eckpunktauswahl</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag (vertex selection)</source>
        <translation>Ziehen (Eckpunktauswahl)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select the vertices of the cut tetrahedra in the rectangle</source>
        <translation>Die Eckpunkte der geschnittenen Tetraeder im Rechteck auswählen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>click or drag (vertex selection)</source>
        <translation>klicken oder ziehen (Eckpunktauswahl)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Take vertices from the selection</source>
        <translation>Eckpunkte aus der Auswahl nehmen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select tool</source>
        <translation>Auswahlwerkzeug</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move tool</source>
        <translation>Verschiebewerkzeug</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 held + click</source>
        <translation>%1 gehalten + Klick</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move tool&apos;s axis orientation: Object or World (a menu)</source>
        <translation>Achsenausrichtung des Verschiebewerkzeugs: Objekt oder Welt (ein Menü)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rotate tool</source>
        <translation>Rotationswerkzeug</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scale tool</source>
        <translation>Skalierwerkzeug</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Larger / smaller handles</source>
        <translation>Größere / kleinere Griffe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Snap a handle drag</source>
        <translation>Griffziehen einrasten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag across a ring seen as a line</source>
        <translation>Quer über einen als Linie gesehenen Ring ziehen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Turn in its plane (+ and - beside it show which way)</source>
        <translation>In seiner Ebene drehen (+ und - daneben zeigen die Richtung)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Joint Tool</source>
        <translation>Gelenkwerkzeug</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Place a joint on the viewport&apos;s hyperplane, under the last one</source>
        <translation>Ein Gelenk auf die Hyperebene des Ansichtsfensters setzen, unter das letzte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 or %2</source>
        <translation>%1 oder %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>End the chain (the tool ends)</source>
        <translation>Die Kette beenden (das Werkzeug endet)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Turn in xw (left/right), yw (up/down)</source>
        <translation>In xw (links/rechts), yw (hoch/runter) drehen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Turn in zw (left/right)</source>
        <translation>In zw (links/rechts) drehen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move the hyperplane along view w</source>
        <translation>Die Hyperebene entlang Ansicht-w verschieben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move the hyperplane by -0.1 / +0.1 along view w</source>
        <translation>Die Hyperebene um -0,1 / +0,1 entlang Ansicht-w verschieben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Turn in xw by -5 / +5 degrees</source>
        <translation>In xw um -5 / +5 Grad drehen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Turn in yw by -5 / +5 degrees</source>
        <translation>In yw um -5 / +5 Grad drehen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Turn in zw by -5 / +5 degrees</source>
        <translation>In zw um -5 / +5 Grad drehen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Slice</source>
        <translation>Schnitt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Projection</source>
        <translation>Projektion</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Projection with slice</source>
        <translation>Projektion mit Schnitt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Each shape&apos;s own mode</source>
        <translation>Modus jeder Form</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Parallel / perspective projection</source>
        <translation>Parallel- / Perspektivprojektion</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Markers on / off</source>
        <translation>Markierungen ein / aus</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Grid on / off</source>
        <translation>Raster ein / aus</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Keymap: %1</source>
        <translation>Tastenbelegung: %1</translation>
    </message>
    <message>
        <location filename="../libs/viewport/src/navigation4d.cpp" line="+45"/>
        <source>Created the 4D camera %1, which 4D navigation moves: a shape&apos;s marker is red above its hyperplane, blue below, white on it</source>
        <translation>4D-Kamera %1 angelegt, die die 4D-Navigation bewegt: die Markierung einer Form ist rot über ihrer Hyperebene, blau darunter, weiß auf ihr</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Move %1 along w</source>
        <translation>%1 entlang w verschieben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Turn %1 (%2)</source>
        <translation>%1 drehen (%2)</translation>
    </message>
    <message>
        <location filename="../libs/viewport/src/viewport_input.cpp" line="+349"/>
        <source>%1 %2%3°</source>
        <translation>%1 %2%3°</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Move %1</source>
        <translation>%1 verschieben</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Scale %1</source>
        <translation>%1 skalieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rotate %1 (%2)</source>
        <translation>%1 rotieren (%2)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Move Axis</source>
        <translation>Verschiebeachsen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Object</source>
        <translation>Objekt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>World</source>
        <translation>Welt</translation>
    </message>
</context>
<context>
    <name>fourveo::viewport::ViewportPane</name>
    <message>
        <location filename="../libs/viewport/src/viewport_pane.cpp" line="+72"/>
        <source>Slice</source>
        <translation>Schnitt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Projection</source>
        <translation>Projektion</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Both</source>
        <translation>Beides</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>As set per shape</source>
        <translation>Wie je Form eingestellt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Perspective</source>
        <translation>Perspektivisch</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Parallel</source>
        <translation>Parallel</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Viewport %1</source>
        <translation>Ansichtsfenster %1</translation>
    </message>
</context>
<context>
    <name>fourveo::viz</name>
    <message>
        <location filename="../libs/viz/src/frame_range.cpp" line="+53"/>
        <source>frame %1: %2</source>
        <translation>Bild %1: %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>object &apos;%1&apos;: %2 in view space, which single precision cannot hold (OBJ and USD files store floats, at most ±3.4e+38); bring its transform, its parents&apos; or the camera&apos;s back in range</source>
        <translation>Objekt &apos;%1&apos;: %2 im Ansichtsraum, was einfache Genauigkeit nicht fassen kann (OBJ- und USD-Dateien speichern Gleitkommazahlen, höchstens ±3.4e+38); bringen Sie seine Transformation, die seiner Eltern oder die der Kamera wieder in diesen Bereich</translation>
    </message>
    <message>
        <location line="+75"/>
        <source>object &apos;%1&apos;: its transform to view space is not finite (its scales or translations, with its parents&apos; and the camera&apos;s, overflow double precision); bring them back in range</source>
        <translation>Objekt &apos;%1&apos;: Seine Transformation in den Ansichtsraum ist nicht endlich (seine Skalierungen oder Verschiebungen übersteigen zusammen mit denen seiner Eltern und der Kamera die doppelte Genauigkeit); bringen Sie sie wieder in den Bereich</translation>
    </message>
</context>
</TS>
