<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>Commands</name>
    <message>
        <source>Snap split to edges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Snap outline to edges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move region down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move region up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hide region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit silhouette</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change split gap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use silhouette as contour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop using silhouette as contour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change stroke reach</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change texture mapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change blending</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove palette placement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move palette placement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Place on palette</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scale palette placement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotate palette placement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add normal stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete split</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear far side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark far side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shift texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scale texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotate texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change texture wrap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paste texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pin texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move silhouette point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Draw silhouette</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add split</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move stroke point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move split point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move split</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete stroke point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete split point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete silhouette point</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>DocumentPipeline</name>
    <message>
        <source>Computing %1…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Export</name>
    <message>
        <source>the file written cannot be read back (the disk may be full)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the file written lacks part %1 (the disk may be full)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>part %1 of the file written has the wrong size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>part %1 of the file written cannot be read back (the disk may be full)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TIFF has no layer opacity: each region&apos;s opacity is applied to its pixels, and hidden regions are left clear. The first page is the finished picture.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Photoshop documents hold at most 30 000 pixels a side.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each layer is a full-size part in linear light; most image viewers show only the first, the finished picture.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The layers are too large for a Photoshop document (over 4 GB). Export them as OpenRaster (.ora) or TIFF (.tif) instead.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A Photoshop document holds at most 30 000 pixels a side, and this picture is %1 × %2. Export the layers as OpenRaster (.ora) or TIFF (.tif) instead.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no image to export.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot;: unsupported format (use .png, .jpg, .tif or .exr)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot;: unsupported layered format (use .psd, .tif, .ora or .exr)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no region &quot;%1&quot;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose at least one map to export.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Region &quot;%1&quot; has no texture, so it has no uv map.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Region &quot;%1&quot; could not be computed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot replace the maps: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>RegionItem</name>
    <message>
        <source>gap %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>far</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>RegionsPanel</name>
    <message>
        <source>Left side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Upper side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lower side</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Paste textures onto objects in photos by sketching their shape.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the editor in language &lt;code&gt; (%1) this time.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An image or .tsk project to open.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::CanvasView</name>
    <message>
        <source>Open a photo to begin: File ▸ New from Image (Ctrl+N), or drop a photo here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Outline the object to texture: with the Silhouette tool (S), click around it, or drag around it. The outline follows the photo&apos;s edges.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::DepthPanel</name>
    <message>
        <source>Perspective</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make the texture shrink with distance, from the relative depths below</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nearest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Furthest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance from the eye to the nearest point of the object, relative to the distance to the picture plane (1: on the plane; 2: twice as far)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance from the eye to the furthest point of the object, relative to the distance to the picture plane (1: on the plane; 2: twice as far)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>×</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark the nearest and furthest points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Depth not estimated yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimated depth: nearest %1 px at (%2, %3), furthest %4 px at (%5, %6).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Furthest ×%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nearest ×%1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::Document</name>
    <message>
        <source>Untitled</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::DocumentPipeline</name>
    <message>
        <source>Stopped</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::ExportDialog</name>
    <message>
        <source>Normals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Texture coordinates (uv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flattened image (PNG, JPEG, TIFF, EXR)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Layers for GIMP, Krita and Photoshop (PSD, TIFF, OpenRaster, EXR)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maps of a region (normals, depth, uv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>JPEG quality:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The photo is the bottom layer; each region is a layer named after it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenGL (y up)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DirectX (y down)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenEXR, 32-bit float</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG, 16-bit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Region:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maps:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal map:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Format:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Photoshop (*.psd);;Layered TIFF (*.tif *.tiff);;OpenRaster (*.ora);;Multi-part OpenEXR (*.exr)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maps (*.exr *.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG (*.png);;JPEG (*.jpg *.jpeg);;TIFF (*.tif *.tiff);;OpenEXR (*.exr)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export To</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each map goes to its own file next to this one, e.g. %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a file to export to.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use a file name ending in .png, .jpg, .tif or .exr.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use a file name ending in .psd, .tif, .ora or .exr.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::LightControl</name>
    <message>
        <source>Drag to move the light of the clay view</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::MainWindow</name>
    <message>
        <source>About TexSketch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;TexSketch %1&lt;/h3&gt;&lt;p&gt;Paste textures onto objects in photos and drawings, following the shape you sketch.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Fit to Window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Actual Pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show &amp;Result Only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hides outlines, strokes, markers and overlays to show the picture as it will be exported.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;User Guide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About TexSketch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TexSketch User Guide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Regions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;original&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a photo with File ▸ New from Image, or drop one here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x %1, y %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Showing the result only. Press H to show outlines and strokes again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Outlines and strokes are shown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1[*] — TexSketch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TexSketch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Showing a coarse preview of the normals…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Region “%1”: the texture&apos;s pin is outside the region, so the texture is pinned at the nearest inside point (%2, %3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop computing; what is shown stays</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show &amp;Normals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show Texture &amp;Distortion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Heat map of how far the texture is from lying flat on the surface: blue none, red a quarter off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normals as &amp;Colours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normals as C&amp;lay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lights the clay preview of the shape (View ▸ Show Normals). It does not change the picture: for that, set Photo&apos;s light in Regions.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clay Preview Light</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.tif *.tiff *.exr *.bmp *.webp *.tga);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TexSketch projects (*.tsk)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New from Image…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>untitled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New Project from Image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not open the file.

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opened %1 (%2 × %3 pixels)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Project As</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not save the project. Your work is still open and nothing was changed on the disk. If the folder is full or read-only, save to another place.

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exporting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export cancelled; nothing was written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not export.

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the changes to “%1” before closing?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved Changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear List</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not write a recovery copy: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TexSketch did not close properly. Unsaved work on “%1” from %2 was kept.

Restore it? If you discard it, it is deleted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recover Unsaved Work</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Restore</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Discard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recovery copy cannot be read, so it was deleted.

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restored the work from %1; save it to keep it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Textures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drop the texture on a region.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tools</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Magnetic Outlines</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Magnetic outlines (M): silhouettes and splits follow the photo&apos;s edges. Hold Ctrl for a straight segment.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Snap &amp;Outline to Edges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moves the selected region&apos;s outline onto the photo&apos;s nearest strong edges.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Snap S&amp;plit to Edges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moves the selected split onto the photo&apos;s nearest strong edge (a crease).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Snap within </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How far Snap Outline to Edges and Snap Split to Edges may move a line, in image pixels.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shape Palettes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Texture Transform</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Silhouettes and splits follow the photo&apos;s edges.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Silhouettes and splits are drawn freely.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a region&apos;s split first (Select tool, click the split).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a region first: its outline will snap to the photo&apos;s edges.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot; has no split to snap.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select the split to snap (Select tool, click the split).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finding the photo&apos;s edges…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No outline was found along the photo&apos;s edges here; nothing changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Snapped to the photo&apos;s edges (moved up to %1 px). Undo restores the line as drawn.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: normal (%2, %3, %4)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::NormalStrokeTool</name>
    <message>
        <source>Normal Stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal stroke: now draw its partner on the convex or concave palette, in the same direction. Esc cancels.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal stroke: draw along the object where you know its shape, then draw the partner path on a palette.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal stroke cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The stroke lies outside the image.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag to draw a normal stroke over a region.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The stroke does not pass over any region: draw normal strokes inside a region&apos;s outline.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The part outside the image was cut off. Now draw its partner on a palette.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Now draw its partner on the convex or concave palette (Esc cancels).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 → palette</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::PalettePanel</name>
    <message>
        <source>One placement for all subregions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When on, a new placement applies to every subregion without one of its own</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove Placement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the placement of the selected subregion</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::PolylineTool</name>
    <message>
        <source>First point placed: click the next points, then double-click or press Enter to end the line; Esc cancels.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::RegionsPanel</name>
    <message>
        <source>Add</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a region: draw its silhouette on the canvas</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the region up (drawn later, on top)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the region down (drawn earlier, below)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete the region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Texture:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opacity:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stroke reach:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How far a normal stroke reshapes the placed shape, in sizes of the region (1: the whole region; smaller: only near the stroke)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Photo&apos;s light:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How much of the photo&apos;s own light and shadow shows on the texture (0: pasted flat, like a sticker; 100: all of it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Part</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Far side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete Part</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete the selected split, stroke or placement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Region &quot;%1&quot;: %2, opacity %3%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Subregions (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Subregion %1 (%2 px)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Subregion %1: %2 pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Splits (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Split %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Depth distance between the two sides of the split, in image pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At (%1, %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Which side of the split lies behind (further from the viewer); used when the gap is above 0. Shift-click a side with the Split tool to mark it on the canvas.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal strokes (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stroke %1 (convex)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stroke %1 (concave)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Placements (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>convex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>concave</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>all subregions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>subregion %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>seed outside the region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Placement %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Placement %1: %2 palette, %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neither side of this split is inside the region, so it cannot have a gap.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is behind. To put the other side behind, choose it under Far side, or Shift-click it with the Split tool.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>That side of the split is outside the region.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::SelectTool</name>
    <message>
        <source>Select/Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select: click a stroke, split, point or subregion; drag to move it; Delete removes it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A silhouette keeps at least three points; delete the region instead.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::ShapePalettes</name>
    <message>
        <source>Draw the partner path on one of the two palettes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a region (or draw one with the Silhouette tool) to place it on a palette.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Placed. Drag inside the outline to move it, the square to scale it, the circle to rotate it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Convex palette: normal (%1, %2, %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Concave palette: normal (%1, %2, %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal stroke %1 added. Draw the next one on the canvas.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal stroke cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Convex (bump)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Concave (dent)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Draw the partner of stroke %1 on a palette</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a palette to place &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag to move, square: scale, circle: rotate</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::SilhouetteTool</name>
    <message>
        <source>Finding the photo&apos;s edges for magnetic outlines: this line is drawn freely.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Silhouette</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Silhouette: the line follows the photo&apos;s edges. Click to add an anchor (Ctrl: a straight segment); click the first anchor, double-click or press Enter to close. Backspace removes the last anchor, Esc cancels.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Silhouette: click the next point; click the first point, double-click or press Enter to close it. Backspace removes a point, Esc cancels.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Silhouette: click around an object, or drag around it: the outline follows its edges (Tools ▸ Magnetic Outlines turns that off). Drag a point of the selected region to move it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Silhouette: drag around an object to outline it, or click point by point. Drag a point of the selected region to move it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The outline is kept inside the image: points outside it move to its edge.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>First anchor placed: move along the object&apos;s edge and click again; Esc cancels.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>First point placed: click the next point around the object; Esc cancels.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Silhouette cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a photo first (File ▸ New from Image).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The outline is too small to make a region; drag around the object.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A silhouette needs at least three points around an area.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The outline holds only %n pixel(s), too few for a region: draw around the object.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Region %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Added &quot;%1&quot; (%n pixel(s)). Next: split it (X), place it on a palette, or draw normal strokes (B).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Points outside the image were moved to its edge. </source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::SplitTool</name>
    <message>
        <source>Split</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Split: click or drag across the region; the stroke follows the photo&apos;s edges (Ctrl: a straight segment). Double-click or Enter ends it. Shift-click the side that lies behind to mark it far.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Split: drag a stroke across the region (or click points, Enter to end). Shift-click the side that lies behind to mark it far.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Split cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The split lies outside the image.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A split needs a stroke: drag across the region.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The split does not cross any region: draw it across a region&apos;s outline.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>&quot;%1&quot; now has %n subregion(s). Set the split&apos;s gap in the Regions panel; Shift-click the side that lies behind.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>The split does not cut &quot;%1&quot; apart: it makes a crease.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The part outside the image was cut off. </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a region with a split first, then Shift-click its far side.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shift-click inside the region, on the side of the split that lies behind.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Marked the far side of split %1; its gap is now 10 px (change it in the Regions panel).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Marked the far side of split %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::TexturePanel</name>
    <message>
        <source>Texture point (%1, %2) chosen: now click the point of the region that should show it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paste the selected texture on the selected region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add an image file as a texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the texture from the project (only when no region uses it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pinpoint: click a point of the texture, then the point of the region that should show it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2 × %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (built-in)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Built-in sample: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a photo first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot;: the file is larger than the limit of %2 MB</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a region first: draw a silhouette around an object.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The region has no pixels inside the image.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click inside the region to pin the texture there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drop the texture inside the region.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no texture &quot;%1&quot;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import Textures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.tif *.tiff *.exr *.bmp *.webp *.tga *.hdr);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not import the texture. %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The texture &quot;%1&quot; is in use; paste another texture on its regions first.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::TexturePointView</name>
    <message>
        <source>Select a texture</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::TextureTool</name>
    <message>
        <source>Texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pinpoint: click the point of the region that should show the chosen texture point (Esc cancels).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Texture: select a region with a texture (paste one from the Textures panel) to move, rotate and scale it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Texture: drag inside the region to move the pin; drag the round knob to rotate (Shift: 15° steps), the square to scale. Ctrl+drag rotates, Alt+drag or Ctrl+Shift+drag scales, Ctrl+wheel scales, Shift+wheel rotates.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click inside a region to pin the texture there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This region has no texture yet: paste one from the Textures panel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pinpoint cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1° (15° steps)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>scale %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pin (%1, %2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::TextureTransformPanel</name>
    <message>
        <source>Pin (image)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pin (texture)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tile size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x of the image point that shows the pinned texture point, in image pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y of the image point that shows the pinned texture point, in image pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>s of the texture point shown at the pin, in texture pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t of the texture point shown at the pin, in texture pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How wide one tile of the texture is on the object where it faces you, in image pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Counter-clockwise turn of the texture about the pin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repeat</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mirror</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clamp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Propagate from the pin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Global (least squares)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Propagate: the paper&apos;s method, spreading from the pin. Global: all pixels at once, so that the error does not pile up far from the pin.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a region with a texture to set its pin, scale and rotation here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has no texture: paste one from the Textures panel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; on %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The pin must be inside the region.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
