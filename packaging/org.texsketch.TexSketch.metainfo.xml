<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata (installed to share/metainfo): what software centres show.
     packaging/test-deb.sh checks it with appstreamcli's validator (without network).
     The screenshots are docs/images/screenshot-*.png, published under texsketch.org/screenshots/. -->
<component type="desktop-application">
  <id>org.texsketch.TexSketch</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>TexSketch</name>
  <summary>Paste textures onto objects in photos by sketching their shape</summary>
  <developer_name>The TexSketch developers</developer_name>

  <description>
    <p>
      TexSketch pastes textures onto objects in photos and drawings so that they follow
      each object's 3D shape, without any 3D model. You outline the object, cut it where its
      surface has sharp edges, and sketch its normals on two shape palettes, a bump and a dent;
      the editor computes the surface's normals, depth and texture coordinates from those few
      strokes and drapes the texture over it, with the photo's own shading if you wish.
    </p>
    <p>Features:</p>
    <ul>
      <li>Outlines drawn by hand or snapped to the object's edges (magnetic outlines)</li>
      <li>Normal strokes matched to the convex and concave shape palettes, with a clay preview of the surface</li>
      <li>Perspective from the relative depth of the nearest and furthest points</li>
      <li>Textures moved, rotated and scaled live on the object; built-in textures and your own images</li>
      <li>Export of the flattened image (PNG, JPEG, TIFF, OpenEXR) or of layers for Photoshop, GIMP and Krita, and of a region's normal, depth and texture coordinate maps</li>
      <li>Unlimited undo, and projects saved as .tsk files that reopen exactly as they were</li>
      <li>A command-line tool, texsketch-cli, that creates, inspects, renders and exports projects in batch</li>
    </ul>
    <p>
      It implements and extends "Texture mapping in images using normal specification via a
      sketching interface" by Songsathaporn, Johan and Nishita.
    </p>
  </description>

  <launchable type="desktop-id">org.texsketch.TexSketch.desktop</launchable>

  <provides>
    <binary>texsketch</binary>
    <binary>texsketch-cli</binary>
    <mediatype>application/x-texsketch</mediatype>
  </provides>

  <url type="homepage">https://texsketch.org/</url>

  <screenshots>
    <screenshot type="default">
      <caption>A ball and a can in a photo, with a checker texture following their shape</caption>
      <image type="source" width="1280" height="800">https://texsketch.org/screenshots/screenshot-editor.png</image>
    </screenshot>
    <screenshot>
      <caption>The sketched normals shown as clay shading</caption>
      <image type="source" width="1280" height="800">https://texsketch.org/screenshots/screenshot-normals.png</image>
    </screenshot>
  </screenshots>

  <keywords>
    <keyword>texture</keyword>
    <keyword>normal map</keyword>
    <keyword>sketch</keyword>
    <keyword>photo</keyword>
    <keyword>shading</keyword>
  </keywords>

  <supports>
    <control>pointing</control>
    <control>keyboard</control>
  </supports>

  <content_rating type="oars-1.1"/>

  <releases>
    <release version="0.1.0" date="2026-12-18">
      <description>
        <p>The first release: the editor, the .tsk project format and the texsketch-cli command-line tool.</p>
      </description>
    </release>
  </releases>
</component>
