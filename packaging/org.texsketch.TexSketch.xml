<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-texsketch">
    <comment>TexSketch project</comment>
    <glob pattern="*.tsk"/>
    <magic priority="60">
      <match type="string" offset="30" value="mimetypeapplication/x-texsketch"/>
    </magic>
  </mime-type>
</mime-info>
