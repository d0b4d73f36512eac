<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>Commands</name>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="96"/>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="99"/>
        <location filename="../widgets/tools/TextureTool.cpp" line="335"/>
        <location filename="../widgets/tools/TextureTool.cpp" line="405"/>
        <source>Move texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="102"/>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="105"/>
        <source>Shift texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="108"/>
        <location filename="../widgets/tools/TextureTool.cpp" line="352"/>
        <location filename="../widgets/tools/TextureTool.cpp" line="407"/>
        <location filename="../widgets/tools/TextureTool.cpp" line="441"/>
        <source>Scale texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="111"/>
        <location filename="../widgets/tools/TextureTool.cpp" line="344"/>
        <location filename="../widgets/tools/TextureTool.cpp" line="406"/>
        <location filename="../widgets/tools/TextureTool.cpp" line="452"/>
        <source>Rotate texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="216"/>
        <source>Change texture wrap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="304"/>
        <source>Paste texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="311"/>
        <source>Pin texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/commands/TextureCommands.cpp" line="11"/>
        <source>Import texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/commands/TextureCommands.cpp" line="32"/>
        <source>Remove texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/commands/RegionCommands.cpp" line="16"/>
        <source>Add region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/commands/RegionCommands.cpp" line="34"/>
        <source>Delete region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/commands/RegionCommands.cpp" line="57"/>
        <source>Move region down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/commands/RegionCommands.cpp" line="57"/>
        <source>Move region up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/commands/RegionCommands.cpp" line="97"/>
        <source>Rename region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/commands/RegionCommands.cpp" line="103"/>
        <source>Show region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/commands/RegionCommands.cpp" line="103"/>
        <source>Hide region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/commands/RegionCommands.cpp" line="109"/>
        <source>Edit silhouette</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/commands/RegionCommands.cpp" line="122"/>
        <source>Change split gap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/commands/RegionCommands.cpp" line="142"/>
        <source>Use silhouette as contour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/commands/RegionCommands.cpp" line="142"/>
        <source>Stop using silhouette as contour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/commands/RegionCommands.cpp" line="148"/>
        <source>Change depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/commands/RegionCommands.cpp" line="163"/>
        <source>Change texture mapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/commands/RegionCommands.cpp" line="168"/>
        <source>Change blending</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>DocumentPipeline</name>
    <message>
        <location filename="../core/document/worker/DocumentPipeline.cpp" line="136"/>
        <source>Computing %1…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Export</name>
    <message>
        <location filename="../core/document/export/LayeredExport.cpp" line="191"/>
        <source>TIFF pages have no names: the layers lose their names. Pages are in this order: the composite, the base image, then the regions bottom to top. Use OpenRaster (.ora) or OpenEXR (.exr) to keep the names.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/worker/ExportJob.cpp" line="14"/>
        <source>There is no image to export.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/worker/ExportJob.cpp" line="18"/>
        <source>&quot;%1&quot;: unsupported format (use .png, .jpg, .tif or .exr)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/worker/ExportJob.cpp" line="22"/>
        <source>&quot;%1&quot;: unsupported layered format (use .ora, .exr or .tif)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/worker/ExportJob.cpp" line="27"/>
        <source>There is no region &quot;%1&quot;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/worker/ExportJob.cpp" line="29"/>
        <source>Choose at least one map to export.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/worker/ExportJob.cpp" line="32"/>
        <source>Region &quot;%1&quot; has no texture, so it has no uv map.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/document/worker/ExportJob.cpp" line="67"/>
        <source>Region &quot;%1&quot; could not be computed.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>RegionItem</name>
    <message>
        <location filename="../widgets/canvas/RegionItem.cpp" line="158"/>
        <source>far</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>RegionsPanel</name>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="87"/>
        <source>Left side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="88"/>
        <source>Upper side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="89"/>
        <source>Right side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="90"/>
        <source>Lower side</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/editor/main.cpp" line="16"/>
        <source>Paste textures onto objects in photos by sketching their shape.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/editor/main.cpp" line="19"/>
        <source>An image or .tsk project to open.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::DepthPanel</name>
    <message>
        <location filename="../widgets/panels/DepthPanel.cpp" line="159"/>
        <source>Perspective</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/DepthPanel.cpp" line="160"/>
        <source>Make the texture shrink with distance, from the relative depths below</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/DepthPanel.cpp" line="161"/>
        <location filename="../widgets/panels/DepthPanel.cpp" line="266"/>
        <source>Nearest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/DepthPanel.cpp" line="162"/>
        <location filename="../widgets/panels/DepthPanel.cpp" line="264"/>
        <source>Furthest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/DepthPanel.cpp" line="163"/>
        <source>Distance from the eye to the %1 point of the object, relative to the distance to the picture plane (1: on the plane; 2: twice as far)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/DepthPanel.cpp" line="165"/>
        <location filename="../widgets/panels/DepthPanel.cpp" line="166"/>
        <source>nearest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/DepthPanel.cpp" line="167"/>
        <location filename="../widgets/panels/DepthPanel.cpp" line="168"/>
        <source>furthest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/DepthPanel.cpp" line="169"/>
        <location filename="../widgets/panels/DepthPanel.cpp" line="170"/>
        <source>×</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/DepthPanel.cpp" line="171"/>
        <source>Mark the nearest and furthest points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/DepthPanel.cpp" line="228"/>
        <source>Depth not estimated yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/DepthPanel.cpp" line="233"/>
        <source>Estimated depth: nearest %1 px at (%2, %3), furthest %4 px at (%5, %6).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/DepthPanel.cpp" line="264"/>
        <source>Furthest ×%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/DepthPanel.cpp" line="266"/>
        <source>Nearest ×%1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::Document</name>
    <message>
        <location filename="../core/document/Document.cpp" line="102"/>
        <source>Untitled</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::DocumentPipeline</name>
    <message>
        <location filename="../core/document/worker/DocumentPipeline.cpp" line="280"/>
        <source>Stopped</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::ExportDialog</name>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="47"/>
        <source>Normals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="48"/>
        <source>Depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="49"/>
        <source>Texture coordinates (uv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="54"/>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="100"/>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="215"/>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="56"/>
        <source>Flattened image (PNG, JPEG, TIFF, EXR)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="57"/>
        <source>Layers for GIMP and Krita (OpenRaster .ora, EXR, TIFF)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="58"/>
        <source>Maps of a region (normals, depth, uv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="60"/>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="70"/>
        <source>JPEG quality:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="73"/>
        <source>The photo is the bottom layer; each region is a layer named after it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="81"/>
        <source>OpenGL (y up)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="82"/>
        <source>DirectX (y down)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="83"/>
        <source>OpenEXR, 32-bit float</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="84"/>
        <source>PNG, 16-bit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="85"/>
        <source>Region:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="90"/>
        <source>Maps:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="91"/>
        <source>Normal map:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="92"/>
        <source>Format:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="103"/>
        <source>Export:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="104"/>
        <source>File:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="147"/>
        <source>OpenRaster (*.ora);;Multi-part OpenEXR (*.exr);;Multi-page TIFF (*.tif *.tiff)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="148"/>
        <source>Maps (*.exr *.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="149"/>
        <source>PNG (*.png);;JPEG (*.jpg *.jpeg);;TIFF (*.tif *.tiff);;OpenEXR (*.exr)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="150"/>
        <source>Export To</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="171"/>
        <source>Each map goes to its own file next to this one, e.g. %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="207"/>
        <source>Choose a file to export to.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="209"/>
        <source>Use a file name ending in .png, .jpg, .tif or .exr.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/ExportDialog.cpp" line="211"/>
        <source>Use a file name ending in .ora, .exr or .tif.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::LightControl</name>
    <message>
        <location filename="../widgets/display/LightControl.cpp" line="15"/>
        <source>Drag to move the light of the clay view</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::MainWindow</name>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="34"/>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="35"/>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="36"/>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="44"/>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="45"/>
        <source>&amp;About TexSketch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="46"/>
        <source>About TexSketch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="47"/>
        <source>&lt;h3&gt;TexSketch %1&lt;/h3&gt;&lt;p&gt;Paste textures onto objects in photos and drawings, following the shape you sketch.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="61"/>
        <source>Regions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="68"/>
        <source>&lt;original&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="69"/>
        <source>Undo History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="90"/>
        <source>x %1, y %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="93"/>
        <source>%1%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="95"/>
        <source>Open a photo with File ▸ New from Image, or drop one here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="100"/>
        <source>Zoom &amp;In</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="102"/>
        <source>Zoom &amp;Out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="104"/>
        <source>&amp;Fit to Window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="106"/>
        <source>&amp;Actual Pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="133"/>
        <source>%1[*] — TexSketch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow.cpp" line="163"/>
        <source>TexSketch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Compute.cpp" line="33"/>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Compute.cpp" line="34"/>
        <source>Stop computing; what is shown stays</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Compute.cpp" line="53"/>
        <source>Show &amp;Normals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Compute.cpp" line="59"/>
        <source>Normals as &amp;Colours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Compute.cpp" line="60"/>
        <source>Normals as C&amp;lay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Compute.cpp" line="70"/>
        <source>Light</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Compute.cpp" line="103"/>
        <source>Showing a coarse preview of the normals…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Edit.cpp" line="14"/>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Edit.cpp" line="17"/>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="36"/>
        <source>Images (*.png *.jpg *.jpeg *.tif *.tiff *.exr *.bmp *.webp *.tga);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="41"/>
        <source>TexSketch projects (*.tsk)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="53"/>
        <source>&amp;New from Image…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="56"/>
        <source>&amp;Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="59"/>
        <source>Open &amp;Recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="61"/>
        <source>&amp;Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="64"/>
        <source>Save &amp;As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="68"/>
        <source>&amp;Export…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="72"/>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="79"/>
        <source>New Project from Image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="86"/>
        <source>Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="100"/>
        <source>Could not open the file.

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="105"/>
        <source>Opened %1 (%2 × %3 pixels)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="124"/>
        <source>untitled.tsk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="125"/>
        <source>Save Project As</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="137"/>
        <source>Could not save the project. Your work is still open; try another location.

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="142"/>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="150"/>
        <source>untitled.png</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="164"/>
        <source>Exporting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="164"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="187"/>
        <source>Export cancelled; nothing was written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="191"/>
        <source>Could not export.

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="194"/>
        <source>Exported %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="206"/>
        <source>Save the changes to “%1” before closing?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="211"/>
        <source>Unsaved Changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_File.cpp" line="247"/>
        <source>Clear List</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Textures.cpp" line="23"/>
        <source>Textures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Textures.cpp" line="62"/>
        <source>Drop the texture on a region.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Tools.cpp" line="49"/>
        <source>Tools</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Tools.cpp" line="55"/>
        <source>&amp;Tools</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Tools.cpp" line="62"/>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Tools.cpp" line="87"/>
        <source>Shape Palettes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Tools.cpp" line="103"/>
        <source>Texture Transform</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Tools.cpp" line="109"/>
        <source>Depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/mainwindow/MainWindow_Tools.cpp" line="197"/>
        <source>%1: normal (%2, %3, %4)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::NormalStrokeTool</name>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="510"/>
        <source>Normal Stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="512"/>
        <source>Normal stroke: now draw its partner on the convex or concave palette, in the same direction. Esc cancels.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="515"/>
        <source>Normal stroke: draw along the object where you know its shape, then draw the partner path on a palette.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="571"/>
        <location filename="../widgets/tools/DrawingTools.cpp" line="580"/>
        <source>Normal stroke cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="601"/>
        <source>The stroke lies outside the image.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="602"/>
        <source>Drag to draw a normal stroke over a region.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="607"/>
        <source>The stroke does not pass over any region: draw normal strokes inside a region&apos;s outline.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="614"/>
        <source>The part outside the image was cut off. Now draw its partner on a palette.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="615"/>
        <source>Now draw its partner on the convex or concave palette (Esc cancels).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="635"/>
        <source>%1 → palette</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::PalettePanel</name>
    <message>
        <location filename="../widgets/palette/PalettePanel.cpp" line="43"/>
        <source>One placement for all subregions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/palette/PalettePanel.cpp" line="44"/>
        <source>When on, a new placement applies to every subregion without one of its own</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/palette/PalettePanel.cpp" line="45"/>
        <source>Remove Placement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/palette/PalettePanel.cpp" line="46"/>
        <source>Remove the placement of the selected subregion</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::RegionsPanel</name>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="192"/>
        <source>Add</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="193"/>
        <source>Add a region: draw its silhouette on the canvas</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="194"/>
        <source>Move the region up (drawn later, on top)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="195"/>
        <source>Move the region down (drawn earlier, below)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="196"/>
        <source>Delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="197"/>
        <source>Delete the region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="198"/>
        <source>Texture:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="199"/>
        <source>Opacity:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="200"/>
        <source>Part</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="200"/>
        <source>Gap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="200"/>
        <source>Far side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="201"/>
        <source>Delete Part</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="202"/>
        <source>Delete the selected split, stroke or placement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="264"/>
        <source>no texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="265"/>
        <source>Region &quot;%1&quot;: %2, opacity %3%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="288"/>
        <source>None</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="325"/>
        <source>Subregions (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="327"/>
        <source>Subregion %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="328"/>
        <source>%1 px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="330"/>
        <source>Splits (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="334"/>
        <source>Split %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="339"/>
        <source> px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="342"/>
        <source>Depth distance between the two sides of the split, in image pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="350"/>
        <source>Not set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="351"/>
        <source>Side 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="352"/>
        <source>Side 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="361"/>
        <source>At (%1, %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="366"/>
        <source>Which side of the split lies behind (further from the viewer); used when the gap is above 0. Shift-click a side with the Split tool to mark it on the canvas.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="375"/>
        <source>Normal strokes (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="379"/>
        <source>Stroke %1 (convex)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="380"/>
        <source>Stroke %1 (concave)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="385"/>
        <source>Placements (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="388"/>
        <source>convex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="388"/>
        <source>concave</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="390"/>
        <source>all subregions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="391"/>
        <source>subregion %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="392"/>
        <source>seed outside the region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="394"/>
        <source>Placement %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="397"/>
        <source>Placement %1: %2 palette, %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/RegionsPanel.cpp" line="591"/>
        <source>That side of the split is outside the region.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::SelectTool</name>
    <message>
        <location filename="../widgets/tools/SelectTool.cpp" line="33"/>
        <source>Select/Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/SelectTool.cpp" line="34"/>
        <source>Select: click a stroke, split, point or subregion; drag to move it; Delete removes it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/SelectTool.cpp" line="249"/>
        <source>A silhouette keeps at least three points; delete the region instead.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::ShapePalettes</name>
    <message>
        <location filename="../widgets/palette/ShapePalettes.cpp" line="347"/>
        <source>Draw the partner path on one of the two palettes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/palette/ShapePalettes.cpp" line="358"/>
        <source>Select a region (or draw one with the Silhouette tool) to place it on a palette.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/palette/ShapePalettes.cpp" line="397"/>
        <source>Placed. Drag inside the outline to move it, the square to scale it, the circle to rotate it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/palette/ShapePalettes.cpp" line="411"/>
        <source>Convex palette: normal (%1, %2, %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/palette/ShapePalettes.cpp" line="412"/>
        <source>Concave palette: normal (%1, %2, %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/palette/ShapePalettes.cpp" line="525"/>
        <source>Normal stroke %1 added. Draw the next one on the canvas.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/palette/ShapePalettes.cpp" line="534"/>
        <source>Normal stroke cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/palette/ShapePalettes.cpp" line="647"/>
        <source>Convex (bump)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/palette/ShapePalettes.cpp" line="647"/>
        <source>Concave (dent)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/palette/ShapePalettes.cpp" line="655"/>
        <source>Draw the partner of stroke %1 on a palette</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/palette/ShapePalettes.cpp" line="659"/>
        <source>Click a palette to place &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/palette/ShapePalettes.cpp" line="661"/>
        <source>Drag to move, square: scale, circle: rotate</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::SilhouetteTool</name>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="133"/>
        <source>Silhouette</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="135"/>
        <source>Silhouette: click the next point; click the first point, double-click or press Enter to close it. Backspace removes a point, Esc cancels.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="138"/>
        <source>Silhouette: drag around an object to outline it, or click point by point. Drag a point of the selected region to move it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="193"/>
        <source>The outline is kept inside the image: points outside it move to its edge.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="250"/>
        <source>Silhouette cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="270"/>
        <source>Open a photo first (File ▸ New from Image).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="279"/>
        <source>The outline is too small to make a region; drag around the object.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="280"/>
        <source>A silhouette needs at least three points around an area.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="295"/>
        <source>Region %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="305"/>
        <source>Added &quot;%1&quot; (%2 pixels). Next: split it (X), place it on a palette, or draw normal strokes (B).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="310"/>
        <source>Points outside the image were moved to its edge. </source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::SplitTool</name>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="338"/>
        <source>Split</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="339"/>
        <source>Split: drag a stroke across the region (or click points, Enter to end). Shift-click the side that lies behind to mark it far.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="395"/>
        <source>Split cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="416"/>
        <source>The split lies outside the image.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="417"/>
        <source>A split needs a stroke: drag across the region.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="423"/>
        <source>The split does not cross any region: draw it across a region&apos;s outline.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="434"/>
        <source>&quot;%1&quot; now has %2 subregions. Set the split&apos;s gap in the Regions panel; Shift-click the side that lies behind.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="438"/>
        <source>The split does not cut &quot;%1&quot; apart: it makes a crease.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="440"/>
        <source>The part outside the image was cut off. </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="450"/>
        <source>Select a region with a split first, then Shift-click its far side.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="455"/>
        <source>Shift-click inside the region, on the side of the split that lies behind.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="481"/>
        <source>Marked the far side of split %1; its gap is now 10 px (change it in the Regions panel).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/DrawingTools.cpp" line="484"/>
        <source>Marked the far side of split %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::TexturePanel</name>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="103"/>
        <source>Import…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="104"/>
        <source>Use</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="105"/>
        <source>Remove</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="119"/>
        <source>Paste the selected texture on the selected region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="120"/>
        <source>Add an image file as a texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="121"/>
        <source>Remove the texture from the project (only when no region uses it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="135"/>
        <source>Pinpoint: click a point of the texture, then the point of the region that should show it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="145"/>
        <source>Texture point (%1, %2) chosen: now click the point of the region that should show it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="234"/>
        <source>%1 (%2 × %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="252"/>
        <source>Built-in sample: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="271"/>
        <source>Open a photo first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="276"/>
        <location filename="../widgets/textures/TexturePanel.cpp" line="290"/>
        <source>&quot;%1&quot;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="280"/>
        <source>&quot;%1&quot;: the file is larger than 1 GiB</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="324"/>
        <source>Select a region first: draw a silhouette around an object.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="329"/>
        <source>The region has no pixels inside the image.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="338"/>
        <source>Click inside the region to pin the texture there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="339"/>
        <source>Drop the texture inside the region.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="351"/>
        <source>There is no texture &quot;%1&quot;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="384"/>
        <source>Import Textures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="385"/>
        <source>Images (*.png *.jpg *.jpeg *.tif *.tiff *.exr *.bmp *.webp *.tga *.hdr);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="389"/>
        <source>Could not import the texture. %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/textures/TexturePanel.cpp" line="412"/>
        <source>The texture &quot;%1&quot; is in use; paste another texture on its regions first.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::TexturePointView</name>
    <message>
        <location filename="../widgets/textures/TexturePointView.cpp" line="85"/>
        <source>Select a texture</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::TextureTool</name>
    <message>
        <location filename="../widgets/tools/TextureTool.cpp" line="134"/>
        <source>Texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/TextureTool.cpp" line="141"/>
        <source>Pinpoint: click the point of the region that should show the chosen texture point (Esc cancels).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/TextureTool.cpp" line="145"/>
        <source>Texture: select a region with a texture (paste one from the Textures panel) to move, rotate and scale it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/TextureTool.cpp" line="149"/>
        <source>Texture: drag inside the region to move the pin; drag the round knob to rotate (Shift: 15° steps), the square to scale. Ctrl+drag rotates, Alt+drag or Ctrl+Shift+drag scales, Ctrl+wheel scales, Shift+wheel rotates.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/TextureTool.cpp" line="263"/>
        <source>Click inside a region to pin the texture there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/TextureTool.cpp" line="283"/>
        <source>This region has no texture yet: paste one from the Textures panel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/TextureTool.cpp" line="400"/>
        <source>Pinpoint cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/TextureTool.cpp" line="565"/>
        <source>%1° (15° steps)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/TextureTool.cpp" line="565"/>
        <source>%1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/TextureTool.cpp" line="568"/>
        <source>scale %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/tools/TextureTool.cpp" line="571"/>
        <source>pin (%1, %2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ts::TextureTransformPanel</name>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="132"/>
        <source>Pin (image)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="133"/>
        <source>Pin (texture)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="134"/>
        <source>Scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="135"/>
        <source>Rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="136"/>
        <source>Wrap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="137"/>
        <source>Mapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="138"/>
        <source>x of the image point that shows the pinned texture point, in image pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="139"/>
        <source>y of the image point that shows the pinned texture point, in image pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="140"/>
        <source>s of the texture point shown at the pin, in texture pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="141"/>
        <source>t of the texture point shown at the pin, in texture pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="142"/>
        <source>Texels per unit of surface length: larger values make the texture look smaller</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="143"/>
        <source>Counter-clockwise turn of the texture about the pin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="144"/>
        <source>°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="145"/>
        <source>Repeat</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="146"/>
        <source>Mirror</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="147"/>
        <source>Clamp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="148"/>
        <source>Propagate from the pin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="149"/>
        <source>Global (least squares)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="150"/>
        <source>Propagate: the paper&apos;s method, spreading from the pin. Global: all pixels at once, so that the error does not pile up far from the pin.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="164"/>
        <source>No region selected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="166"/>
        <source>%1 has no texture: paste one from the Textures panel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="169"/>
        <source>&lt;b&gt;%1&lt;/b&gt; on %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../widgets/panels/TextureTransformPanel.cpp" line="203"/>
        <source>The pin must be inside the region.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
