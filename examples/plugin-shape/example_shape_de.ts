<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>example.cubic-pyramid</name>
    <message>
        <location filename="cubic_pyramid_plugin.cpp" line="+108"/>
        <source>Cubic pyramid</source>
        <translation>Würfelpyramide</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>a cube in w = 0 coned to an apex at w = height (example plugin)</source>
        <translation>ein Würfel in w = 0, zu einer Spitze bei w = Höhe verjüngt (Beispiel-Plug-in)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>edge length of the base cube</source>
        <translation>Kantenlänge des Grundwürfels</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>w of the apex above the cube</source>
        <translation>w der Spitze über dem Würfel</translation>
    </message>
</context>
</TS>
