<?xml version="1.0" encoding="UTF-8"?>
<!-- The .fourveo scene file type, named by fourveo.desktop's MimeType, for file managers. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-fourveo-scene">
    <comment>Fourveo scene</comment>
    <comment xml:lang="de">Fourveo-Szene</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.fourveo"/>
  </mime-type>
</mime-info>
