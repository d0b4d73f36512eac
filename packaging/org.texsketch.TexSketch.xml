<?xml version="1.0" encoding="UTF-8"?>
<!-- The .tsk project type for shared-mime-info (installed to share/mime/packages).
     A .tsk is a ZIP whose first entry is `mimetype`, stored, holding
     `application/x-texsketch` (shared/spec/tsk-v1.md): as for OpenDocument files,
     the name is at byte 30 and the type at byte 38, so a project is recognised by
     its contents as well as by its name. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-texsketch">
    <comment>TexSketch project</comment>
    <sub-class-of type="application/zip"/>
    <icon name="org.texsketch.TexSketch"/>
    <generic-icon name="image-x-generic"/>
    <magic priority="70">
      <match type="string" value="PK\003\004" offset="0">
        <match type="string" value="mimetype" offset="30">
          <match type="string" value="application/x-texsketch" offset="38"/>
        </match>
      </match>
    </magic>
    <glob pattern="*.tsk"/>
  </mime-type>
</mime-info>
