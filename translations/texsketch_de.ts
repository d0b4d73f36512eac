<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>Commands</name>
    <message>
        <source>Snap split to edges</source>
        <translation>Trennlinie an Kanten ausrichten</translation>
    </message>
    <message>
        <source>Snap outline to edges</source>
        <translation>Umriss an Kanten ausrichten</translation>
    </message>
    <message>
        <source>Add region</source>
        <translation>Bereich hinzufügen</translation>
    </message>
    <message>
        <source>Delete region</source>
        <translation>Bereich löschen</translation>
    </message>
    <message>
        <source>Move region down</source>
        <translation>Bereich nach unten verschieben</translation>
    </message>
    <message>
        <source>Move region up</source>
        <translation>Bereich nach oben verschieben</translation>
    </message>
    <message>
        <source>Rename region</source>
        <translation>Bereich umbenennen</translation>
    </message>
    <message>
        <source>Show region</source>
        <translation>Bereich einblenden</translation>
    </message>
    <message>
        <source>Hide region</source>
        <translation>Bereich ausblenden</translation>
    </message>
    <message>
        <source>Edit silhouette</source>
        <translation>Silhouette bearbeiten</translation>
    </message>
    <message>
        <source>Change split gap</source>
        <translation>Abstand der Trennlinie ändern</translation>
    </message>
    <message>
        <source>Use silhouette as contour</source>
        <translation>Silhouette als Kontur verwenden</translation>
    </message>
    <message>
        <source>Stop using silhouette as contour</source>
        <translation>Silhouette nicht mehr als Kontur verwenden</translation>
    </message>
    <message>
        <source>Change stroke reach</source>
        <translation>Reichweite der Striche ändern</translation>
    </message>
    <message>
        <source>Change depth</source>
        <translation>Tiefe ändern</translation>
    </message>
    <message>
        <source>Change texture mapping</source>
        <translation>Texturzuordnung ändern</translation>
    </message>
    <message>
        <source>Change blending</source>
        <translation>Überblendung ändern</translation>
    </message>
    <message>
        <source>Import texture</source>
        <translation>Textur importieren</translation>
    </message>
    <message>
        <source>Remove texture</source>
        <translation>Textur entfernen</translation>
    </message>
    <message>
        <source>Remove palette placement</source>
        <translation>Platzierung auf der Palette entfernen</translation>
    </message>
    <message>
        <source>Move palette placement</source>
        <translation>Platzierung auf der Palette verschieben</translation>
    </message>
    <message>
        <source>Place on palette</source>
        <translation>Auf Palette platzieren</translation>
    </message>
    <message>
        <source>Scale palette placement</source>
        <translation>Platzierung auf der Palette skalieren</translation>
    </message>
    <message>
        <source>Rotate palette placement</source>
        <translation>Platzierung auf der Palette drehen</translation>
    </message>
    <message>
        <source>Add normal stroke</source>
        <translation>Normalenstrich hinzufügen</translation>
    </message>
    <message>
        <source>Delete split</source>
        <translation>Trennlinie löschen</translation>
    </message>
    <message>
        <source>Delete stroke</source>
        <translation>Strich löschen</translation>
    </message>
    <message>
        <source>Clear far side</source>
        <translation>Hintere Seite zurücksetzen</translation>
    </message>
    <message>
        <source>Mark far side</source>
        <translation>Hintere Seite markieren</translation>
    </message>
    <message>
        <source>Change texture</source>
        <translation>Textur ändern</translation>
    </message>
    <message>
        <source>Move texture</source>
        <translation>Textur verschieben</translation>
    </message>
    <message>
        <source>Shift texture</source>
        <translation>Textur versetzen</translation>
    </message>
    <message>
        <source>Scale texture</source>
        <translation>Textur skalieren</translation>
    </message>
    <message>
        <source>Rotate texture</source>
        <translation>Textur drehen</translation>
    </message>
    <message>
        <source>Change texture wrap</source>
        <translation>Texturrand ändern</translation>
    </message>
    <message>
        <source>Paste texture</source>
        <translation>Textur einfügen</translation>
    </message>
    <message>
        <source>Pin texture</source>
        <translation>Textur fixieren</translation>
    </message>
    <message>
        <source>Move silhouette point</source>
        <translation>Silhouettenpunkt verschieben</translation>
    </message>
    <message>
        <source>Draw silhouette</source>
        <translation>Silhouette zeichnen</translation>
    </message>
    <message>
        <source>Add split</source>
        <translation>Trennlinie hinzufügen</translation>
    </message>
    <message>
        <source>Move stroke point</source>
        <translation>Strichpunkt verschieben</translation>
    </message>
    <message>
        <source>Move stroke</source>
        <translation>Strich verschieben</translation>
    </message>
    <message>
        <source>Move split point</source>
        <translation>Punkt der Trennlinie verschieben</translation>
    </message>
    <message>
        <source>Move split</source>
        <translation>Trennlinie verschieben</translation>
    </message>
    <message>
        <source>Delete stroke point</source>
        <translation>Strichpunkt löschen</translation>
    </message>
    <message>
        <source>Delete split point</source>
        <translation>Punkt der Trennlinie löschen</translation>
    </message>
    <message>
        <source>Delete silhouette point</source>
        <translation>Silhouettenpunkt löschen</translation>
    </message>
    <message>
        <source>There is no such region.</source>
        <translation>Diesen Bereich gibt es nicht.</translation>
    </message>
    <message>
        <source>The region has no such split.</source>
        <translation>Der Bereich hat keine solche Trennlinie.</translation>
    </message>
    <message>
        <source>The silhouette has no such point.</source>
        <translation>Die Silhouette hat keinen solchen Punkt.</translation>
    </message>
    <message>
        <source>A silhouette keeps at least three points; delete the region instead.</source>
        <translation>Eine Silhouette behält mindestens drei Punkte; löschen Sie stattdessen den Bereich.</translation>
    </message>
    <message>
        <source>The split has no far side.</source>
        <translation>Die Trennlinie hat keine hintere Seite.</translation>
    </message>
    <message>
        <source>Open a photo first.</source>
        <translation>Öffnen Sie zuerst ein Foto.</translation>
    </message>
    <message>
        <source>Select a region first: draw a silhouette around an object.</source>
        <translation>Wählen Sie zuerst einen Bereich aus: Zeichnen Sie eine Silhouette um einen Gegenstand.</translation>
    </message>
    <message>
        <source>The region has no pixels inside the image.</source>
        <translation>Der Bereich hat keine Pixel innerhalb des Bildes.</translation>
    </message>
    <message>
        <source>Click inside the region to pin the texture there.</source>
        <translation>Klicken Sie in den Bereich, um die Textur dort zu fixieren.</translation>
    </message>
    <message>
        <source>Drop the texture inside the region.</source>
        <translation>Ziehen Sie die Textur in den Bereich.</translation>
    </message>
    <message>
        <source>There is no texture &quot;%1&quot;.</source>
        <translation>Es gibt keine Textur „%1“.</translation>
    </message>
</context>
<context>
    <name>DocumentPipeline</name>
    <message>
        <source>Computing %1…</source>
        <translation>%1 wird berechnet…</translation>
    </message>
</context>
<context>
    <name>Export</name>
    <message>
        <source>the file written cannot be read back (the disk may be full)</source>
        <translation>die geschriebene Datei lässt sich nicht zurücklesen (der Datenträger ist vielleicht voll)</translation>
    </message>
    <message>
        <source>the file written lacks part %1 (the disk may be full)</source>
        <translation>in der geschriebenen Datei fehlt Teil %1 (der Datenträger ist vielleicht voll)</translation>
    </message>
    <message>
        <source>part %1 of the file written has the wrong size</source>
        <translation>Teil %1 der geschriebenen Datei hat die falsche Größe</translation>
    </message>
    <message>
        <source>part %1 of the file written cannot be read back (the disk may be full)</source>
        <translation>Teil %1 der geschriebenen Datei lässt sich nicht zurücklesen (der Datenträger ist vielleicht voll)</translation>
    </message>
    <message>
        <source>TIFF has no layer opacity: each region&apos;s opacity is applied to its pixels, and hidden regions are left clear. The first page is the finished picture.</source>
        <translation>TIFF kennt keine Ebenendeckkraft: Die Deckkraft jedes Bereichs wird auf seine Pixel angewendet, ausgeblendete Bereiche bleiben leer. Die erste Seite ist das fertige Bild.</translation>
    </message>
    <message>
        <source>Photoshop documents hold at most 30 000 pixels a side.</source>
        <translation>Photoshop-Dokumente fassen höchstens 30 000 Pixel pro Seite.</translation>
    </message>
    <message>
        <source>Each layer is a full-size part in linear light; most image viewers show only the first, the finished picture.</source>
        <translation>Jede Ebene ist ein Teil in voller Größe mit linearem Licht; die meisten Bildbetrachter zeigen nur den ersten, das fertige Bild.</translation>
    </message>
    <message>
        <source>The layers are too large for a Photoshop document (over 4 GB). Export them as OpenRaster (.ora) or TIFF (.tif) instead.</source>
        <translation>Die Ebenen sind zu groß für ein Photoshop-Dokument (über 4 GB). Exportieren Sie sie stattdessen als OpenRaster (.ora) oder TIFF (.tif).</translation>
    </message>
    <message>
        <source>A Photoshop document holds at most 30 000 pixels a side, and this picture is %1 × %2. Export the layers as OpenRaster (.ora) or TIFF (.tif) instead.</source>
        <translation>Ein Photoshop-Dokument fasst höchstens 30 000 Pixel pro Seite, dieses Bild ist %1 × %2 groß. Exportieren Sie die Ebenen stattdessen als OpenRaster (.ora) oder TIFF (.tif).</translation>
    </message>
    <message>
        <source>There is no image to export.</source>
        <translation>Es gibt kein Bild zum Exportieren.</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: unsupported format (use .png, .jpg, .tif or .exr)</source>
        <translation>„%1“: Format nicht unterstützt (verwenden Sie .png, .jpg, .tif oder .exr)</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: unsupported layered format (use .psd, .tif, .ora or .exr)</source>
        <translation>„%1“: Ebenenformat nicht unterstützt (verwenden Sie .psd, .tif, .ora oder .exr)</translation>
    </message>
    <message>
        <source>There is no region &quot;%1&quot;.</source>
        <translation>Es gibt keinen Bereich „%1“.</translation>
    </message>
    <message>
        <source>Choose at least one map to export.</source>
        <translation>Wählen Sie mindestens eine Map zum Exportieren.</translation>
    </message>
    <message>
        <source>Region &quot;%1&quot; has no texture, so it has no uv map.</source>
        <translation>Bereich „%1“ hat keine Textur und daher keine UV-Map.</translation>
    </message>
    <message>
        <source>Region &quot;%1&quot; could not be computed.</source>
        <translation>Bereich „%1“ konnte nicht berechnet werden.</translation>
    </message>
    <message>
        <source>cannot replace the maps: %1</source>
        <translation>die Maps lassen sich nicht ersetzen: %1</translation>
    </message>
</context>
<context>
    <name>ImageFile</name>
    <message>
        <source>&quot;%1&quot;: %2</source>
        <translation>„%1“: %2</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: the file is larger than the limit of %2 MB</source>
        <translation>„%1“: Die Datei ist größer als die Grenze von %2 MB</translation>
    </message>
</context>
<context>
    <name>RegionItem</name>
    <message>
        <source>gap %1</source>
        <translation>Abstand %1</translation>
    </message>
    <message>
        <source>far</source>
        <translation>hinten</translation>
    </message>
</context>
<context>
    <name>RegionsPanel</name>
    <message>
        <source>Left side</source>
        <translation>Linke Seite</translation>
    </message>
    <message>
        <source>Upper side</source>
        <translation>Obere Seite</translation>
    </message>
    <message>
        <source>Right side</source>
        <translation>Rechte Seite</translation>
    </message>
    <message>
        <source>Lower side</source>
        <translation>Untere Seite</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Paste textures onto objects in photos by sketching their shape.</source>
        <translation>Texturen auf Gegenstände in Fotos legen, indem man ihre Form skizziert.</translation>
    </message>
    <message>
        <source>Show the editor in language &lt;code&gt; (%1) this time.</source>
        <translation>Den Editor diesmal in der Sprache &lt;code&gt; (%1) zeigen.</translation>
    </message>
    <message>
        <source>An image or .tsk project to open.</source>
        <translation>Ein Bild oder ein .tsk-Projekt zum Öffnen.</translation>
    </message>
</context>
<context>
    <name>ts::CanvasView</name>
    <message>
        <source>Open a photo to begin: File ▸ New from Image (Ctrl+N), or drop a photo here.</source>
        <translation>Öffnen Sie zu Beginn ein Foto: Datei ▸ Neu aus Bild (Strg+N), oder ziehen Sie ein Foto hierher.</translation>
    </message>
    <message>
        <source>Outline the object to texture: with the Silhouette tool (S), click around it, or drag around it. The outline follows the photo&apos;s edges.</source>
        <translation>Umreißen Sie den Gegenstand, der eine Textur bekommen soll: Klicken Sie mit dem Silhouette-Werkzeug (S) um ihn herum, oder ziehen Sie um ihn herum. Der Umriss folgt den Kanten des Fotos.</translation>
    </message>
</context>
<context>
    <name>ts::DepthPanel</name>
    <message>
        <source>Perspective</source>
        <translation>Perspektive</translation>
    </message>
    <message>
        <source>Make the texture shrink with distance, from the relative depths below</source>
        <translation>Die Textur mit der Entfernung kleiner werden lassen, nach den relativen Tiefen unten</translation>
    </message>
    <message>
        <source>Nearest</source>
        <translation>Vorn</translation>
    </message>
    <message>
        <source>Furthest</source>
        <translation>Hinten</translation>
    </message>
    <message>
        <source>Distance from the eye to the nearest point of the object, relative to the distance to the picture plane (1: on the plane; 2: twice as far)</source>
        <translation>Abstand vom Auge zum vordersten Punkt des Gegenstands, im Verhältnis zum Abstand zur Bildebene (1: auf der Ebene; 2: doppelt so weit)</translation>
    </message>
    <message>
        <source>Distance from the eye to the furthest point of the object, relative to the distance to the picture plane (1: on the plane; 2: twice as far)</source>
        <translation>Abstand vom Auge zum hintersten Punkt des Gegenstands, im Verhältnis zum Abstand zur Bildebene (1: auf der Ebene; 2: doppelt so weit)</translation>
    </message>
    <message>
        <source>×</source>
        <translation>×</translation>
    </message>
    <message>
        <source>Mark the nearest and furthest points</source>
        <translation>Vordersten und hintersten Punkt markieren</translation>
    </message>
    <message>
        <source>Depth not estimated yet.</source>
        <translation>Die Tiefe ist noch nicht geschätzt.</translation>
    </message>
    <message>
        <source>Estimated depth: nearest %1 px at (%2, %3), furthest %4 px at (%5, %6).</source>
        <translation>Geschätzte Tiefe: vorn %1 px bei (%2, %3), hinten %4 px bei (%5, %6).</translation>
    </message>
    <message>
        <source>Furthest ×%1</source>
        <translation>Hinten ×%1</translation>
    </message>
    <message>
        <source>Nearest ×%1</source>
        <translation>Vorn ×%1</translation>
    </message>
</context>
<context>
    <name>ts::Document</name>
    <message>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
</context>
<context>
    <name>ts::DocumentPipeline</name>
    <message>
        <source>Stopped</source>
        <translation>Angehalten</translation>
    </message>
</context>
<context>
    <name>ts::ExportDialog</name>
    <message>
        <source>Normals</source>
        <translation>Normalen</translation>
    </message>
    <message>
        <source>Depth</source>
        <translation>Tiefe</translation>
    </message>
    <message>
        <source>Texture coordinates (uv)</source>
        <translation>Texturkoordinaten (UV)</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <source>Flattened image (PNG, JPEG, TIFF, EXR)</source>
        <translation>Reduziertes Bild (PNG, JPEG, TIFF, EXR)</translation>
    </message>
    <message>
        <source>Layers for GIMP, Krita and Photoshop (PSD, TIFF, OpenRaster, EXR)</source>
        <translation>Ebenen für GIMP, Krita und Photoshop (PSD, TIFF, OpenRaster, EXR)</translation>
    </message>
    <message>
        <source>Maps of a region (normals, depth, uv)</source>
        <translation>Maps eines Bereichs (Normalen, Tiefe, UV)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>JPEG quality:</source>
        <translation>JPEG-Qualität:</translation>
    </message>
    <message>
        <source>The photo is the bottom layer; each region is a layer named after it.</source>
        <translation>Das Foto ist die unterste Ebene; jeder Bereich wird eine Ebene mit seinem Namen.</translation>
    </message>
    <message>
        <source>OpenGL (y up)</source>
        <translation>OpenGL (y nach oben)</translation>
    </message>
    <message>
        <source>DirectX (y down)</source>
        <translation>DirectX (y nach unten)</translation>
    </message>
    <message>
        <source>OpenEXR, 32-bit float</source>
        <translation>OpenEXR, 32-Bit-Gleitkomma</translation>
    </message>
    <message>
        <source>PNG, 16-bit</source>
        <translation>PNG, 16 Bit</translation>
    </message>
    <message>
        <source>Region:</source>
        <translation>Bereich:</translation>
    </message>
    <message>
        <source>Maps:</source>
        <translation>Zu exportieren:</translation>
    </message>
    <message>
        <source>Normal map:</source>
        <translation>Normal-Map:</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>Dateiformat:</translation>
    </message>
    <message>
        <source>Export:</source>
        <translation>Exportieren:</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Datei:</translation>
    </message>
    <message>
        <source>Photoshop (*.psd);;Layered TIFF (*.tif *.tiff);;OpenRaster (*.ora);;Multi-part OpenEXR (*.exr)</source>
        <translation>Photoshop (*.psd);;TIFF mit Ebenen (*.tif *.tiff);;OpenRaster (*.ora);;Mehrteiliges OpenEXR (*.exr)</translation>
    </message>
    <message>
        <source>Maps (*.exr *.png)</source>
        <translation>Maps (*.exr *.png)</translation>
    </message>
    <message>
        <source>PNG (*.png);;JPEG (*.jpg *.jpeg);;TIFF (*.tif *.tiff);;OpenEXR (*.exr)</source>
        <translation>PNG (*.png);;JPEG (*.jpg *.jpeg);;TIFF (*.tif *.tiff);;OpenEXR (*.exr)</translation>
    </message>
    <message>
        <source>Export To</source>
        <translation>Exportieren nach</translation>
    </message>
    <message>
        <source>Each map goes to its own file next to this one, e.g. %1.</source>
        <translation>Jede Map kommt in eine eigene Datei neben dieser, z. B. %1.</translation>
    </message>
    <message>
        <source>Choose a file to export to.</source>
        <translation>Wählen Sie eine Datei, in die exportiert werden soll.</translation>
    </message>
    <message>
        <source>Use a file name ending in .png, .jpg, .tif or .exr.</source>
        <translation>Verwenden Sie einen Dateinamen, der auf .png, .jpg, .tif oder .exr endet.</translation>
    </message>
    <message>
        <source>Use a file name ending in .psd, .tif, .ora or .exr.</source>
        <translation>Verwenden Sie einen Dateinamen, der auf .psd, .tif, .ora oder .exr endet.</translation>
    </message>
</context>
<context>
    <name>ts::LightControl</name>
    <message>
        <source>Drag to move the light of the clay view</source>
        <translation>Ziehen, um das Licht der Tonansicht zu bewegen</translation>
    </message>
</context>
<context>
    <name>ts::MainWindow</name>
    <message>
        <source>About TexSketch</source>
        <translation>Über TexSketch</translation>
    </message>
    <message>
        <source>&lt;h3&gt;TexSketch %1&lt;/h3&gt;&lt;p&gt;Paste textures onto objects in photos and drawings, following the shape you sketch.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;TexSketch %1&lt;/h3&gt;&lt;p&gt;Texturen auf Gegenstände in Fotos und Zeichnungen legen, der skizzierten Form folgend.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>&amp;Vergrößern</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>Ver&amp;kleinern</translation>
    </message>
    <message>
        <source>&amp;Fit to Window</source>
        <translation>In &amp;Fenster einpassen</translation>
    </message>
    <message>
        <source>&amp;Actual Pixels</source>
        <translation>&amp;Tatsächliche Pixel</translation>
    </message>
    <message>
        <source>Show &amp;Result Only</source>
        <translation>Nur &amp;Ergebnis zeigen</translation>
    </message>
    <message>
        <source>Hides outlines, strokes, markers and overlays to show the picture as it will be exported.</source>
        <translation>Blendet Umrisse, Striche, Markierungen und Überlagerungen aus und zeigt das Bild so, wie es exportiert wird.</translation>
    </message>
    <message>
        <source>&amp;User Guide</source>
        <translation>&amp;Benutzerhandbuch</translation>
    </message>
    <message>
        <source>&amp;About TexSketch</source>
        <translation>&amp;Über TexSketch</translation>
    </message>
    <message>
        <source>TexSketch User Guide</source>
        <translation>TexSketch-Benutzerhandbuch</translation>
    </message>
    <message>
        <source>Regions</source>
        <translation>Bereiche</translation>
    </message>
    <message>
        <source>Undo History</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>&lt;original&gt;</source>
        <translation>&lt;Original&gt;</translation>
    </message>
    <message>
        <source>%1%</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Open a photo with File ▸ New from Image, or drop one here.</source>
        <translation>Öffnen Sie ein Foto mit Datei ▸ Neu aus Bild, oder ziehen Sie eines hierher.</translation>
    </message>
    <message>
        <source>x %1, y %2</source>
        <translation>x %1, y %2</translation>
    </message>
    <message>
        <source>Showing the result only. Press H to show outlines and strokes again.</source>
        <translation>Nur das Ergebnis wird gezeigt. H blendet Umrisse und Striche wieder ein.</translation>
    </message>
    <message>
        <source>Outlines and strokes are shown.</source>
        <translation>Umrisse und Striche werden gezeigt.</translation>
    </message>
    <message>
        <source>%1[*] — TexSketch</source>
        <translation>%1[*] — TexSketch</translation>
    </message>
    <message>
        <source>TexSketch</source>
        <translation>TexSketch</translation>
    </message>
    <message>
        <source>Showing a coarse preview of the normals…</source>
        <translation>Eine grobe Vorschau der Normalen wird gezeigt…</translation>
    </message>
    <message>
        <source>Region “%1”: the texture&apos;s pin is outside the region, so the texture is pinned at the nearest inside point (%2, %3).</source>
        <translation>Bereich „%1“: Der Fixpunkt der Textur liegt außerhalb des Bereichs, daher wird die Textur am nächsten Punkt innerhalb fixiert (%2, %3).</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Anhalten</translation>
    </message>
    <message>
        <source>Stop computing; what is shown stays</source>
        <translation>Berechnung anhalten; was gezeigt wird, bleibt</translation>
    </message>
    <message>
        <source>Show &amp;Normals</source>
        <translation>&amp;Normalen zeigen</translation>
    </message>
    <message>
        <source>Show Texture &amp;Distortion</source>
        <translation>Texturver&amp;zerrung zeigen</translation>
    </message>
    <message>
        <source>Heat map of how far the texture is from lying flat on the surface: blue none, red a quarter off</source>
        <translation>Wärmebild, wie weit die Textur davon abweicht, flach auf der Oberfläche zu liegen: blau keine Abweichung, rot ein Viertel</translation>
    </message>
    <message>
        <source>Normals as &amp;Colours</source>
        <translation>Normalen als Fa&amp;rben</translation>
    </message>
    <message>
        <source>Normals as C&amp;lay</source>
        <translation>Normalen als T&amp;onmodell</translation>
    </message>
    <message>
        <source>Lights the clay preview of the shape (View ▸ Show Normals). It does not change the picture: for that, set Photo&apos;s light in Regions.</source>
        <translation>Beleuchtet die Tonvorschau der Form (Ansicht ▸ Normalen zeigen). Das Bild ändert sich dadurch nicht: Dafür stellen Sie unter Bereiche „Licht des Fotos“ ein.</translation>
    </message>
    <message>
        <source>Clay Preview Light</source>
        <translation>Licht der Tonvorschau</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>&amp;Rückgängig: %1</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>&amp;Wiederholen: %1</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.tif *.tiff *.exr *.bmp *.webp *.tga);;All files (*)</source>
        <translation>Bilder (*.png *.jpg *.jpeg *.tif *.tiff *.exr *.bmp *.webp *.tga);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>TexSketch projects (*.tsk)</source>
        <translation>TexSketch-Projekte (*.tsk)</translation>
    </message>
    <message>
        <source>&amp;New from Image…</source>
        <translation>&amp;Neu aus Bild…</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <source>&amp;Export…</source>
        <translation>&amp;Exportieren…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>unbenannt</translation>
    </message>
    <message>
        <source>New Project from Image</source>
        <translation>Neues Projekt aus Bild</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message>
        <source>Could not open the file.

%1</source>
        <translation>Die Datei konnte nicht geöffnet werden.

%1</translation>
    </message>
    <message>
        <source>Opened %1 (%2 × %3 pixels)</source>
        <translation>%1 geöffnet (%2 × %3 Pixel)</translation>
    </message>
    <message>
        <source>Save Project As</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <source>Could not save the project. Your work is still open and nothing was changed on the disk. If the folder is full or read-only, save to another place.

%1</source>
        <translation>Das Projekt konnte nicht gespeichert werden. Ihre Arbeit ist weiter geöffnet, und auf dem Datenträger wurde nichts geändert. Wenn der Ordner voll oder schreibgeschützt ist, speichern Sie an einem anderen Ort.

%1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Exporting…</source>
        <translation>Wird exportiert…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Export cancelled; nothing was written.</source>
        <translation>Export abgebrochen; es wurde nichts geschrieben.</translation>
    </message>
    <message>
        <source>Could not export.

%1</source>
        <translation>Der Export ist fehlgeschlagen.

%1</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
    <message>
        <source>Save the changes to “%1” before closing?</source>
        <translation>Änderungen an „%1“ vor dem Schließen speichern?</translation>
    </message>
    <message>
        <source>Unsaved Changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>Clear List</source>
        <translation>Liste leeren</translation>
    </message>
    <message>
        <source>Could not write a recovery copy: %1</source>
        <translation>Die Wiederherstellungskopie konnte nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <source>TexSketch did not close properly. Unsaved work on “%1” from %2 was kept.

Restore it? If you discard it, it is deleted.</source>
        <translation>TexSketch wurde nicht ordnungsgemäß beendet. Ungespeicherte Arbeit an „%1“ von %2 wurde aufbewahrt.

Wiederherstellen? Wenn Sie sie verwerfen, wird sie gelöscht.</translation>
    </message>
    <message>
        <source>Recover Unsaved Work</source>
        <translation>Ungespeicherte Arbeit wiederherstellen</translation>
    </message>
    <message>
        <source>&amp;Restore</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <source>&amp;Discard</source>
        <translation>&amp;Verwerfen</translation>
    </message>
    <message>
        <source>The recovery copy cannot be read, so it was deleted.

%1</source>
        <translation>Die Wiederherstellungskopie ist nicht lesbar und wurde daher gelöscht.

%1</translation>
    </message>
    <message>
        <source>Restored the work from %1; save it to keep it.</source>
        <translation>Die Arbeit von %1 wurde wiederhergestellt; speichern Sie sie, um sie zu behalten.</translation>
    </message>
    <message>
        <source>Textures</source>
        <translation>Texturen</translation>
    </message>
    <message>
        <source>Drop the texture on a region.</source>
        <translation>Ziehen Sie die Textur auf einen Bereich.</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <source>Tools</source>
        <translation>Werkzeuge</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>&amp;Magnetic Outlines</source>
        <translation>&amp;Magnetische Umrisse</translation>
    </message>
    <message>
        <source>Magnetic outlines (M): silhouettes and splits follow the photo&apos;s edges. Hold Ctrl for a straight segment.</source>
        <translation>Magnetische Umrisse (M): Silhouetten und Trennlinien folgen den Kanten des Fotos. Strg gedrückt halten für ein gerades Stück.</translation>
    </message>
    <message>
        <source>Snap &amp;Outline to Edges</source>
        <translation>&amp;Umriss an Kanten ausrichten</translation>
    </message>
    <message>
        <source>Moves the selected region&apos;s outline onto the photo&apos;s nearest strong edges.</source>
        <translation>Verschiebt den Umriss des ausgewählten Bereichs auf die nächsten starken Kanten des Fotos.</translation>
    </message>
    <message>
        <source>Snap S&amp;plit to Edges</source>
        <translation>&amp;Trennlinie an Kanten ausrichten</translation>
    </message>
    <message>
        <source>Moves the selected split onto the photo&apos;s nearest strong edge (a crease).</source>
        <translation>Verschiebt die ausgewählte Trennlinie auf die nächste starke Kante des Fotos (eine Falte).</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Snap within </source>
        <translation>Fangradius </translation>
    </message>
    <message>
        <source>How far Snap Outline to Edges and Snap Split to Edges may move a line, in image pixels.</source>
        <translation>Wie weit „Umriss an Kanten ausrichten“ und „Trennlinie an Kanten ausrichten“ eine Linie verschieben dürfen, in Bildpixeln.</translation>
    </message>
    <message>
        <source>Shape Palettes</source>
        <translation>Formpaletten</translation>
    </message>
    <message>
        <source>Texture Transform</source>
        <translation>Texturtransformation</translation>
    </message>
    <message>
        <source>Depth</source>
        <translation>Tiefe</translation>
    </message>
    <message>
        <source>Silhouettes and splits follow the photo&apos;s edges.</source>
        <translation>Silhouetten und Trennlinien folgen den Kanten des Fotos.</translation>
    </message>
    <message>
        <source>Silhouettes and splits are drawn freely.</source>
        <translation>Silhouetten und Trennlinien werden frei gezeichnet.</translation>
    </message>
    <message>
        <source>Select a region&apos;s split first (Select tool, click the split).</source>
        <translation>Wählen Sie zuerst eine Trennlinie eines Bereichs aus (Auswahlwerkzeug, auf die Trennlinie klicken).</translation>
    </message>
    <message>
        <source>Select a region first: its outline will snap to the photo&apos;s edges.</source>
        <translation>Wählen Sie zuerst einen Bereich aus: Sein Umriss wird an den Kanten des Fotos ausgerichtet.</translation>
    </message>
    <message>
        <source>&quot;%1&quot; has no split to snap.</source>
        <translation>„%1“ hat keine Trennlinie zum Ausrichten.</translation>
    </message>
    <message>
        <source>Select the split to snap (Select tool, click the split).</source>
        <translation>Wählen Sie die Trennlinie aus, die ausgerichtet werden soll (Auswahlwerkzeug, auf die Trennlinie klicken).</translation>
    </message>
    <message>
        <source>Finding the photo&apos;s edges…</source>
        <translation>Die Kanten des Fotos werden gesucht…</translation>
    </message>
    <message>
        <source>No outline was found along the photo&apos;s edges here; nothing changed.</source>
        <translation>Hier wurde kein Umriss entlang der Kanten des Fotos gefunden; nichts wurde geändert.</translation>
    </message>
    <message>
        <source>Snapped to the photo&apos;s edges (moved up to %1 px). Undo restores the line as drawn.</source>
        <translation>An den Kanten des Fotos ausgerichtet (um bis zu %1 px verschoben). Rückgängig stellt die Linie wieder her, wie sie gezeichnet war.</translation>
    </message>
    <message>
        <source>%1: normal (%2, %3, %4)</source>
        <translation>%1: Normale (%2, %3, %4)</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Einstellungen…</translation>
    </message>
    <message>
        <source>Re&amp;vert</source>
        <translation>Zu&amp;rücksetzen</translation>
    </message>
    <message>
        <source>Go back to the project as it was last saved</source>
        <translation>Zum zuletzt gespeicherten Stand des Projekts zurückkehren</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>S&amp;chließen</translation>
    </message>
    <message>
        <source>Closed</source>
        <translation>Geschlossen</translation>
    </message>
    <message>
        <source>Go back to “%1” as it was last saved? The changes since then cannot be undone afterwards.</source>
        <translation>„%1“ auf den zuletzt gespeicherten Stand zurücksetzen? Die Änderungen seitdem lassen sich danach nicht wiederherstellen.</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <source>Could not read the saved project, so your work stays as it is.

%1</source>
        <translation>Das gespeicherte Projekt konnte nicht gelesen werden; Ihre Arbeit bleibt, wie sie ist.

%1</translation>
    </message>
    <message>
        <source>Reverted to %1 as saved</source>
        <translation>Auf den gespeicherten Stand von %1 zurückgesetzt</translation>
    </message>
    <message>
        <source>Could not open the demo: there is no room for it in the temporary folder.</source>
        <translation>Die Demo konnte nicht geöffnet werden: Im temporären Ordner ist kein Platz dafür.</translation>
    </message>
    <message>
        <source>Could not open the demo.

%1</source>
        <translation>Die Demo konnte nicht geöffnet werden.

%1</translation>
    </message>
    <message>
        <source>The demo: a ball and a can, outlined and shaped. Try each tool on them.</source>
        <translation>Die Demo: ein Ball und eine Dose, umrissen und geformt. Probieren Sie jedes Werkzeug daran aus.</translation>
    </message>
    <message>
        <source>The demo photo: follow Help ▸ User Guide from its first step.</source>
        <translation>Das Demofoto: Folgen Sie Hilfe ▸ Benutzerhandbuch ab dem ersten Schritt.</translation>
    </message>
</context>
<context>
    <name>ts::NormalStrokeTool</name>
    <message>
        <source>Normal Stroke</source>
        <translation>Normalenstrich</translation>
    </message>
    <message>
        <source>Normal stroke: now draw its partner on the convex or concave palette, in the same direction. Esc cancels.</source>
        <translation>Normalenstrich: Zeichnen Sie jetzt sein Gegenstück in derselben Richtung auf der konvexen oder konkaven Palette. Esc bricht ab.</translation>
    </message>
    <message>
        <source>Normal stroke: draw along the object where you know its shape, then draw the partner path on a palette.</source>
        <translation>Normalenstrich: Zeichnen Sie entlang des Gegenstands, wo Sie seine Form kennen, und dann den Partnerpfad auf einer Palette.</translation>
    </message>
    <message>
        <source>Normal stroke cancelled.</source>
        <translation>Normalenstrich abgebrochen.</translation>
    </message>
    <message>
        <source>The stroke lies outside the image.</source>
        <translation>Der Strich liegt außerhalb des Bildes.</translation>
    </message>
    <message>
        <source>Drag to draw a normal stroke over a region.</source>
        <translation>Ziehen Sie über einen Bereich, um einen Normalenstrich zu zeichnen.</translation>
    </message>
    <message>
        <source>The stroke does not pass over any region: draw normal strokes inside a region&apos;s outline.</source>
        <translation>Der Strich führt über keinen Bereich: Zeichnen Sie Normalenstriche innerhalb des Umrisses eines Bereichs.</translation>
    </message>
    <message>
        <source>The part outside the image was cut off. Now draw its partner on a palette.</source>
        <translation>Der Teil außerhalb des Bildes wurde abgeschnitten. Zeichnen Sie jetzt sein Gegenstück auf einer Palette.</translation>
    </message>
    <message>
        <source>Now draw its partner on the convex or concave palette (Esc cancels).</source>
        <translation>Zeichnen Sie jetzt sein Gegenstück auf der konvexen oder konkaven Palette (Esc bricht ab).</translation>
    </message>
    <message>
        <source>%1 → palette</source>
        <translation>%1 → Palette</translation>
    </message>
</context>
<context>
    <name>ts::PalettePanel</name>
    <message>
        <source>One placement for all subregions</source>
        <translation>Eine Platzierung für alle Teilbereiche</translation>
    </message>
    <message>
        <source>When on, a new placement applies to every subregion without one of its own</source>
        <translation>Wenn eingeschaltet, gilt eine neue Platzierung für jeden Teilbereich ohne eigene</translation>
    </message>
    <message>
        <source>Remove Placement</source>
        <translation>Platzierung entfernen</translation>
    </message>
    <message>
        <source>Remove the placement of the selected subregion</source>
        <translation>Die Platzierung des ausgewählten Teilbereichs entfernen</translation>
    </message>
</context>
<context>
    <name>ts::PartnerPathTool</name>
    <message>
        <source>Partner Path</source>
        <translation>Partnerpfad</translation>
    </message>
    <message>
        <source>Draw the stroke&apos;s partner on the convex or concave palette, in the same direction. Esc cancels the stroke.</source>
        <translation>Zeichnen Sie den Partner des Strichs auf der konvexen oder konkaven Palette, in derselben Richtung. Esc bricht den Strich ab.</translation>
    </message>
</context>
<context>
    <name>ts::PlacementTool</name>
    <message>
        <source>Palette Placement</source>
        <translation>Platzierung auf der Palette</translation>
    </message>
    <message>
        <source>Press on a palette to place the selected region; drag inside its outline to move it, the square to scale it, the circle to rotate it. Delete removes it.</source>
        <translation>Klicken Sie auf eine Palette, um den ausgewählten Bereich zu platzieren; innerhalb des Umrisses ziehen verschiebt ihn, das Quadrat skaliert, der Kreis dreht. Entf entfernt ihn.</translation>
    </message>
</context>
<context>
    <name>ts::PolylineTool</name>
    <message>
        <source>First point placed: click the next points, then double-click or press Enter to end the line; Esc cancels.</source>
        <translation>Erster Punkt gesetzt: Klicken Sie die nächsten Punkte, dann doppelklicken oder die Eingabetaste drücken, um die Linie zu beenden; Esc bricht ab.</translation>
    </message>
</context>
<context>
    <name>ts::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>As the system (%1)</source>
        <translation>Wie das System (%1)</translation>
    </message>
    <message>
        <source>The language of the menus, panels and messages.</source>
        <translation>Die Sprache der Menüs, Bedienfelder und Meldungen.</translation>
    </message>
    <message>
        <source>No palette: I place it</source>
        <translation>Keine Palette: selbst platzieren</translation>
    </message>
    <message>
        <source>The convex palette (a bump)</source>
        <translation>Die konvexe Palette (Wölbung)</translation>
    </message>
    <message>
        <source>The concave palette (a dent)</source>
        <translation>Die konkave Palette (Delle)</translation>
    </message>
    <message>
        <source>A new outline is placed on this palette at once, as the first guess of its shape; move or remove the placement on the palette.</source>
        <translation>Ein neuer Umriss wird sofort auf diese Palette gelegt, als erste Schätzung seiner Form; verschieben oder entfernen Sie die Platzierung auf der Palette.</translation>
    </message>
    <message>
        <source>Fast</source>
        <translation>Schnell</translation>
    </message>
    <message>
        <source>Balanced</source>
        <translation>Ausgewogen</translation>
    </message>
    <message>
        <source>Best</source>
        <translation>Beste</translation>
    </message>
    <message>
        <source>How exactly the shape is solved while you work. Fast answers sooner on large photos; exports are always solved at Best.</source>
        <translation>Wie genau die Form beim Arbeiten berechnet wird. „Schnell“ antwortet bei großen Fotos früher; Exporte werden immer mit „Beste“ berechnet.</translation>
    </message>
    <message>
        <source> min</source>
        <translation> Min.</translation>
    </message>
    <message>
        <source>Never</source>
        <translation>Nie</translation>
    </message>
    <message>
        <source>How often a recovery copy of unsaved work is kept, for after a crash.</source>
        <translation>Wie oft eine Wiederherstellungskopie ungespeicherter Arbeit angelegt wird, für den Fall eines Absturzes.</translation>
    </message>
    <message>
        <source>The colour around the picture on the canvas.</source>
        <translation>Die Farbe um das Bild auf der Arbeitsfläche.</translation>
    </message>
    <message>
        <source>Canvas Background</source>
        <translation>Hintergrund der Arbeitsfläche</translation>
    </message>
    <message>
        <source>How strongly the normals and distortion overlays cover the photo.</source>
        <translation>Wie stark die Überlagerungen für Normalen und Verzerrung das Foto verdecken.</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
    <message>
        <source>&amp;New outlines start on:</source>
        <translation>&amp;Neue Umrisse beginnen auf:</translation>
    </message>
    <message>
        <source>Shape &amp;quality while working:</source>
        <translation>Form&amp;qualität beim Arbeiten:</translation>
    </message>
    <message>
        <source>&amp;Recovery copy every:</source>
        <translation>&amp;Wiederherstellungskopie alle:</translation>
    </message>
    <message>
        <source>Canvas &amp;background:</source>
        <translation>&amp;Hintergrund der Arbeitsfläche:</translation>
    </message>
    <message>
        <source>&amp;Overlay opacity:</source>
        <translation>&amp;Deckkraft der Überlagerungen:</translation>
    </message>
</context>
<context>
    <name>ts::RegionsPanel</name>
    <message>
        <source>Add</source>
        <translation>Hinzufügen</translation>
    </message>
    <message>
        <source>Add a region: draw its silhouette on the canvas</source>
        <translation>Einen Bereich hinzufügen: seine Silhouette auf der Arbeitsfläche zeichnen</translation>
    </message>
    <message>
        <source>Move the region up (drawn later, on top)</source>
        <translation>Den Bereich nach oben verschieben (später gezeichnet, obenauf)</translation>
    </message>
    <message>
        <source>Move the region down (drawn earlier, below)</source>
        <translation>Den Bereich nach unten verschieben (früher gezeichnet, darunter)</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Delete the region</source>
        <translation>Den Bereich löschen</translation>
    </message>
    <message>
        <source>Texture:</source>
        <translation>Textur:</translation>
    </message>
    <message>
        <source>Opacity:</source>
        <translation>Deckkraft:</translation>
    </message>
    <message>
        <source>Stroke reach:</source>
        <translation>Reichweite der Striche:</translation>
    </message>
    <message>
        <source>How far a normal stroke reshapes the placed shape, in sizes of the region (1: the whole region; smaller: only near the stroke)</source>
        <translation>Wie weit ein Normalenstrich die platzierte Form umformt, in Größen des Bereichs (1: der ganze Bereich; kleiner: nur nahe am Strich)</translation>
    </message>
    <message>
        <source>Photo&apos;s light:</source>
        <translation>Licht des Fotos:</translation>
    </message>
    <message>
        <source>How much of the photo&apos;s own light and shadow shows on the texture (0: pasted flat, like a sticker; 100: all of it)</source>
        <translation>Wie viel vom eigenen Licht und Schatten des Fotos auf der Textur erscheint (0: flach aufgeklebt wie ein Aufkleber; 100: alles)</translation>
    </message>
    <message>
        <source>Part</source>
        <translation>Teil</translation>
    </message>
    <message>
        <source>Gap</source>
        <translation>Abstand</translation>
    </message>
    <message>
        <source>Far side</source>
        <translation>Hinten</translation>
    </message>
    <message>
        <source>Delete Part</source>
        <translation>Teil löschen</translation>
    </message>
    <message>
        <source>Delete the selected split, stroke or placement</source>
        <translation>Die ausgewählte Trennlinie, den Strich oder die Platzierung löschen</translation>
    </message>
    <message>
        <source>no texture</source>
        <translation>keine Textur</translation>
    </message>
    <message>
        <source>Region &quot;%1&quot;: %2, opacity %3%</source>
        <translation>Bereich „%1“: %2, Deckkraft %3 %</translation>
    </message>
    <message>
        <source>None</source>
        <translation>Keine</translation>
    </message>
    <message>
        <source>Subregions (%1)</source>
        <translation>Teilbereiche (%1)</translation>
    </message>
    <message>
        <source>Subregion %1 (%2 px)</source>
        <translation>Teilbereich %1 (%2 px)</translation>
    </message>
    <message>
        <source>Subregion %1: %2 pixels</source>
        <translation>Teilbereich %1: %2 Pixel</translation>
    </message>
    <message>
        <source>Splits (%1)</source>
        <translation>Trennlinien (%1)</translation>
    </message>
    <message>
        <source>Split %1</source>
        <translation>Trennlinie %1</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Depth distance between the two sides of the split, in image pixels</source>
        <translation>Tiefenabstand zwischen den beiden Seiten der Trennlinie, in Bildpixeln</translation>
    </message>
    <message>
        <source>Not set</source>
        <translation>Nicht gesetzt</translation>
    </message>
    <message>
        <source>Side 1</source>
        <translation>Seite 1</translation>
    </message>
    <message>
        <source>Side 2</source>
        <translation>Seite 2</translation>
    </message>
    <message>
        <source>At (%1, %2)</source>
        <translation>Bei (%1, %2)</translation>
    </message>
    <message>
        <source>Which side of the split lies behind (further from the viewer); used when the gap is above 0. Shift-click a side with the Split tool to mark it on the canvas.</source>
        <translation>Welche Seite der Trennlinie hinten liegt (weiter vom Betrachter entfernt); gilt, wenn der Abstand über 0 ist. Umschalt-Klick mit dem Trennlinien-Werkzeug auf eine Seite markiert sie auf der Arbeitsfläche.</translation>
    </message>
    <message>
        <source>Normal strokes (%1)</source>
        <translation>Normalenstriche (%1)</translation>
    </message>
    <message>
        <source>Stroke %1 (convex)</source>
        <translation>Strich %1 (konvex)</translation>
    </message>
    <message>
        <source>Stroke %1 (concave)</source>
        <translation>Strich %1 (konkav)</translation>
    </message>
    <message>
        <source>Placements (%1)</source>
        <translation>Platzierungen (%1)</translation>
    </message>
    <message>
        <source>convex</source>
        <translation>konvex</translation>
    </message>
    <message>
        <source>concave</source>
        <translation>konkav</translation>
    </message>
    <message>
        <source>all subregions</source>
        <translation>alle Teilbereiche</translation>
    </message>
    <message>
        <source>subregion %1</source>
        <translation>Teilbereich %1</translation>
    </message>
    <message>
        <source>seed outside the region</source>
        <translation>Startpunkt außerhalb des Bereichs</translation>
    </message>
    <message>
        <source>Placement %1 (%2)</source>
        <translation>Platzierung %1 (%2)</translation>
    </message>
    <message>
        <source>Placement %1: %2 palette, %3</source>
        <translation>Platzierung %1: %2e Palette, %3</translation>
    </message>
    <message>
        <source>Neither side of this split is inside the region, so it cannot have a gap.</source>
        <translation>Keine Seite dieser Trennlinie liegt im Bereich, daher kann sie keinen Abstand haben.</translation>
    </message>
    <message>
        <source>%1 is behind. To put the other side behind, choose it under Far side, or Shift-click it with the Split tool.</source>
        <translation>%1 liegt hinten. Um die andere Seite nach hinten zu legen, wählen Sie sie unter „Hinten“, oder Umschalt-Klick darauf mit dem Trennlinien-Werkzeug.</translation>
    </message>
    <message>
        <source>That side of the split is outside the region.</source>
        <translation>Diese Seite der Trennlinie liegt außerhalb des Bereichs.</translation>
    </message>
</context>
<context>
    <name>ts::SelectTool</name>
    <message>
        <source>Select/Edit</source>
        <translation>Auswählen/Bearbeiten</translation>
    </message>
    <message>
        <source>Select: click a stroke, split, point or subregion; drag to move it; Delete removes it.</source>
        <translation>Auswählen: Klicken Sie auf einen Strich, eine Trennlinie, einen Punkt oder Teilbereich; ziehen verschiebt ihn; Entf löscht ihn.</translation>
    </message>
</context>
<context>
    <name>ts::ShapePalettes</name>
    <message>
        <source>Draw the partner path on one of the two palettes.</source>
        <translation>Zeichnen Sie den Partnerpfad auf einer der beiden Paletten.</translation>
    </message>
    <message>
        <source>Select a region (or draw one with the Silhouette tool) to place it on a palette.</source>
        <translation>Wählen Sie einen Bereich aus (oder zeichnen Sie einen mit dem Silhouette-Werkzeug), um ihn auf einer Palette zu platzieren.</translation>
    </message>
    <message>
        <source>Placed. Drag inside the outline to move it, the square to scale it, the circle to rotate it.</source>
        <translation>Platziert. Innerhalb des Umrisses ziehen verschiebt, das Quadrat skaliert, der Kreis dreht.</translation>
    </message>
    <message>
        <source>Convex palette: normal (%1, %2, %3)</source>
        <translation>Konvexe Palette: Normale (%1, %2, %3)</translation>
    </message>
    <message>
        <source>Concave palette: normal (%1, %2, %3)</source>
        <translation>Konkave Palette: Normale (%1, %2, %3)</translation>
    </message>
    <message>
        <source>Normal stroke %1 added. Draw the next one on the canvas.</source>
        <translation>Normalenstrich %1 hinzugefügt. Zeichnen Sie den nächsten auf der Arbeitsfläche.</translation>
    </message>
    <message>
        <source>Normal stroke cancelled.</source>
        <translation>Normalenstrich abgebrochen.</translation>
    </message>
    <message>
        <source>Convex (bump)</source>
        <translation>Konvex (Wölbung)</translation>
    </message>
    <message>
        <source>Concave (dent)</source>
        <translation>Konkav (Delle)</translation>
    </message>
    <message>
        <source>Draw the partner of stroke %1 on a palette</source>
        <translation>Gegenstück von Strich %1 auf einer Palette zeichnen</translation>
    </message>
    <message>
        <source>Click a palette to place &quot;%1&quot;</source>
        <translation>Auf eine Palette klicken, um „%1“ zu platzieren</translation>
    </message>
    <message>
        <source>Drag to move, square: scale, circle: rotate</source>
        <translation>Ziehen: verschieben, Quadrat: skalieren, Kreis: drehen</translation>
    </message>
</context>
<context>
    <name>ts::SilhouetteTool</name>
    <message>
        <source>Finding the photo&apos;s edges for magnetic outlines: this line is drawn freely.</source>
        <translation>Die Kanten des Fotos für magnetische Umrisse werden noch gesucht: Diese Linie wird frei gezeichnet.</translation>
    </message>
    <message>
        <source>Silhouette</source>
        <translation>Silhouette</translation>
    </message>
    <message>
        <source>Silhouette: the line follows the photo&apos;s edges. Click to add an anchor (Ctrl: a straight segment); click the first anchor, double-click or press Enter to close. Backspace removes the last anchor, Esc cancels.</source>
        <translation>Silhouette: Die Linie folgt den Kanten des Fotos. Klicken setzt einen Ankerpunkt (Strg: ein gerades Stück); auf den ersten Ankerpunkt klicken, doppelklicken oder die Eingabetaste drücken schließt sie. Rücktaste entfernt den letzten Ankerpunkt, Esc bricht ab.</translation>
    </message>
    <message>
        <source>Silhouette: click the next point; click the first point, double-click or press Enter to close it. Backspace removes a point, Esc cancels.</source>
        <translation>Silhouette: Klicken Sie den nächsten Punkt; auf den ersten Punkt klicken, doppelklicken oder die Eingabetaste drücken schließt sie. Rücktaste entfernt einen Punkt, Esc bricht ab.</translation>
    </message>
    <message>
        <source>Silhouette: click around an object, or drag around it: the outline follows its edges (Tools ▸ Magnetic Outlines turns that off). Drag a point of the selected region to move it.</source>
        <translation>Silhouette: Klicken Sie um einen Gegenstand herum oder ziehen Sie um ihn herum: Der Umriss folgt seinen Kanten (Werkzeuge ▸ Magnetische Umrisse schaltet das aus). Ziehen Sie einen Punkt des ausgewählten Bereichs, um ihn zu verschieben.</translation>
    </message>
    <message>
        <source>Silhouette: drag around an object to outline it, or click point by point. Drag a point of the selected region to move it.</source>
        <translation>Silhouette: Ziehen Sie um einen Gegenstand herum, um ihn zu umreißen, oder klicken Sie Punkt für Punkt. Ziehen Sie einen Punkt des ausgewählten Bereichs, um ihn zu verschieben.</translation>
    </message>
    <message>
        <source>The outline is kept inside the image: points outside it move to its edge.</source>
        <translation>Der Umriss bleibt innerhalb des Bildes: Punkte außerhalb rücken an seinen Rand.</translation>
    </message>
    <message>
        <source>First anchor placed: move along the object&apos;s edge and click again; Esc cancels.</source>
        <translation>Erster Ankerpunkt gesetzt: Fahren Sie an der Kante des Gegenstands entlang und klicken Sie erneut; Esc bricht ab.</translation>
    </message>
    <message>
        <source>First point placed: click the next point around the object; Esc cancels.</source>
        <translation>Erster Punkt gesetzt: Klicken Sie den nächsten Punkt um den Gegenstand; Esc bricht ab.</translation>
    </message>
    <message>
        <source>Silhouette cancelled.</source>
        <translation>Silhouette abgebrochen.</translation>
    </message>
    <message>
        <source>Open a photo first (File ▸ New from Image).</source>
        <translation>Öffnen Sie zuerst ein Foto (Datei ▸ Neu aus Bild).</translation>
    </message>
    <message>
        <source>The outline is too small to make a region; drag around the object.</source>
        <translation>Der Umriss ist zu klein für einen Bereich; ziehen Sie um den Gegenstand herum.</translation>
    </message>
    <message>
        <source>A silhouette needs at least three points around an area.</source>
        <translation>Eine Silhouette braucht mindestens drei Punkte um eine Fläche.</translation>
    </message>
    <message numerus="yes">
        <source>The outline holds only %n pixel(s), too few for a region: draw around the object.</source>
        <translation>
            <numerusform>Der Umriss enthält nur %n Pixel, zu wenig für einen Bereich: Zeichnen Sie um den Gegenstand herum.</numerusform>
            <numerusform>Der Umriss enthält nur %n Pixel, zu wenig für einen Bereich: Zeichnen Sie um den Gegenstand herum.</numerusform>
        </translation>
    </message>
    <message>
        <source>Region %1</source>
        <translation>Bereich %1</translation>
    </message>
    <message numerus="yes">
        <source>Added &quot;%1&quot; (%n pixel(s)). Next: split it (X), place it on a palette, or draw normal strokes (B).</source>
        <translation>
            <numerusform>„%1“ hinzugefügt (%n Pixel). Als Nächstes: Trennen (X), auf einer Palette platzieren oder Normalenstriche zeichnen (B).</numerusform>
            <numerusform>„%1“ hinzugefügt (%n Pixel). Als Nächstes: Trennen (X), auf einer Palette platzieren oder Normalenstriche zeichnen (B).</numerusform>
        </translation>
    </message>
    <message>
        <source>Points outside the image were moved to its edge. </source>
        <translation>Punkte außerhalb des Bildes wurden an seinen Rand verschoben. </translation>
    </message>
</context>
<context>
    <name>ts::SplitTool</name>
    <message>
        <source>Split</source>
        <translation>Trennlinie</translation>
    </message>
    <message>
        <source>Split: click or drag across the region; the stroke follows the photo&apos;s edges (Ctrl: a straight segment). Double-click or Enter ends it. Shift-click the side that lies behind to mark it far.</source>
        <translation>Trennlinie: Klicken oder ziehen Sie quer über den Bereich; der Strich folgt den Kanten des Fotos (Strg: ein gerades Stück). Doppelklick oder Eingabetaste beendet ihn. Umschalt-Klick auf die hintere Seite markiert sie als hinten.</translation>
    </message>
    <message>
        <source>Split: drag a stroke across the region (or click points, Enter to end). Shift-click the side that lies behind to mark it far.</source>
        <translation>Trennlinie: Ziehen Sie einen Strich quer über den Bereich (oder klicken Sie Punkte, Eingabetaste beendet). Umschalt-Klick auf die hintere Seite markiert sie als hinten.</translation>
    </message>
    <message>
        <source>Split cancelled.</source>
        <translation>Trennlinie abgebrochen.</translation>
    </message>
    <message>
        <source>The split lies outside the image.</source>
        <translation>Die Trennlinie liegt außerhalb des Bildes.</translation>
    </message>
    <message>
        <source>A split needs a stroke: drag across the region.</source>
        <translation>Eine Trennlinie braucht einen Strich: Ziehen Sie quer über den Bereich.</translation>
    </message>
    <message>
        <source>The split does not cross any region: draw it across a region&apos;s outline.</source>
        <translation>Die Trennlinie kreuzt keinen Bereich: Zeichnen Sie sie quer über den Umriss eines Bereichs.</translation>
    </message>
    <message numerus="yes">
        <source>&quot;%1&quot; now has %n subregion(s). Set the split&apos;s gap in the Regions panel; Shift-click the side that lies behind.</source>
        <translation>
            <numerusform>„%1“ hat jetzt %n Teilbereich. Stellen Sie den Abstand der Trennlinie im Bereich-Bedienfeld ein; Umschalt-Klick auf die Seite, die hinten liegt.</numerusform>
            <numerusform>„%1“ hat jetzt %n Teilbereiche. Stellen Sie den Abstand der Trennlinie im Bereich-Bedienfeld ein; Umschalt-Klick auf die Seite, die hinten liegt.</numerusform>
        </translation>
    </message>
    <message>
        <source>The split does not cut &quot;%1&quot; apart: it makes a crease.</source>
        <translation>Die Trennlinie teilt „%1“ nicht: Sie bildet eine Falte.</translation>
    </message>
    <message>
        <source>The part outside the image was cut off. </source>
        <translation>Der Teil außerhalb des Bildes wurde abgeschnitten. </translation>
    </message>
    <message>
        <source>Select a region with a split first, then Shift-click its far side.</source>
        <translation>Wählen Sie zuerst einen Bereich mit einer Trennlinie aus, dann Umschalt-Klick auf seine hintere Seite.</translation>
    </message>
    <message>
        <source>Shift-click inside the region, on the side of the split that lies behind.</source>
        <translation>Umschalt-Klick innerhalb des Bereichs, auf die Seite der Trennlinie, die hinten liegt.</translation>
    </message>
    <message>
        <source>Marked the far side of split %1.</source>
        <translation>Hintere Seite von Trennlinie %1 markiert.</translation>
    </message>
    <message>
        <source>Marked the far side of split %1; its gap is now %2 px (change it in the Regions panel).</source>
        <translation>Hintere Seite von Trennlinie %1 markiert; ihr Abstand ist jetzt %2 px (im Bereich-Bedienfeld änderbar).</translation>
    </message>
</context>
<context>
    <name>ts::TexturePanel</name>
    <message>
        <source>Texture point (%1, %2) chosen: now click the point of the region that should show it.</source>
        <translation>Texturpunkt (%1, %2) gewählt: Klicken Sie jetzt auf den Punkt des Bereichs, der ihn zeigen soll.</translation>
    </message>
    <message>
        <source>Import…</source>
        <translation>Importieren…</translation>
    </message>
    <message>
        <source>Use</source>
        <translation>Verwenden</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Paste the selected texture on the selected region</source>
        <translation>Die ausgewählte Textur auf den ausgewählten Bereich legen</translation>
    </message>
    <message>
        <source>Add an image file as a texture</source>
        <translation>Eine Bilddatei als Textur hinzufügen</translation>
    </message>
    <message>
        <source>Remove the texture from the project (only when no region uses it)</source>
        <translation>Die Textur aus dem Projekt entfernen (nur wenn kein Bereich sie verwendet)</translation>
    </message>
    <message>
        <source>Pinpoint: click a point of the texture, then the point of the region that should show it.</source>
        <translation>Punktgenau: Klicken Sie auf einen Punkt der Textur, dann auf den Punkt des Bereichs, der ihn zeigen soll.</translation>
    </message>
    <message>
        <source>%1 (%2 × %3)</source>
        <translation>%1 (%2 × %3)</translation>
    </message>
    <message>
        <source>%1 (built-in)</source>
        <translation>%1 (eingebaut)</translation>
    </message>
    <message>
        <source>Built-in sample: %1</source>
        <translation>Eingebautes Muster: %1</translation>
    </message>
    <message>
        <source>Import Textures</source>
        <translation>Texturen importieren</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.tif *.tiff *.exr *.bmp *.webp *.tga *.hdr);;All files (*)</source>
        <translation>Bilder (*.png *.jpg *.jpeg *.tif *.tiff *.exr *.bmp *.webp *.tga *.hdr);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Could not import the texture. %1</source>
        <translation>Die Textur konnte nicht importiert werden. %1</translation>
    </message>
    <message>
        <source>The texture &quot;%1&quot; is in use; paste another texture on its regions first.</source>
        <translation>Die Textur „%1“ wird verwendet; legen Sie zuerst eine andere Textur auf ihre Bereiche.</translation>
    </message>
</context>
<context>
    <name>ts::TexturePointView</name>
    <message>
        <source>Select a texture</source>
        <translation>Wählen Sie eine Textur</translation>
    </message>
</context>
<context>
    <name>ts::TextureTool</name>
    <message>
        <source>Texture</source>
        <translation>Textur</translation>
    </message>
    <message>
        <source>Pinpoint: click the point of the region that should show the chosen texture point (Esc cancels).</source>
        <translation>Punktgenau: Klicken Sie auf den Punkt des Bereichs, der den gewählten Texturpunkt zeigen soll (Esc bricht ab).</translation>
    </message>
    <message>
        <source>Texture: select a region with a texture (paste one from the Textures panel) to move, rotate and scale it.</source>
        <translation>Textur: Wählen Sie einen Bereich mit Textur aus (legen Sie eine aus dem Texturen-Bedienfeld auf), um sie zu verschieben, zu drehen und zu skalieren.</translation>
    </message>
    <message>
        <source>Texture: drag inside the region to move the pin; drag the round knob to rotate (Shift: 15° steps), the square to scale. Ctrl+drag rotates, Alt+drag or Ctrl+Shift+drag scales, Ctrl+wheel scales, Shift+wheel rotates.</source>
        <translation>Textur: Innerhalb des Bereichs ziehen verschiebt den Fixpunkt; den runden Knopf ziehen dreht (Umschalt: 15°-Schritte), das Quadrat skaliert. Strg+Ziehen dreht, Alt+Ziehen oder Strg+Umschalt+Ziehen skaliert, Strg+Mausrad skaliert, Umschalt+Mausrad dreht.</translation>
    </message>
    <message>
        <source>Click inside a region to pin the texture there.</source>
        <translation>Klicken Sie in einen Bereich, um die Textur dort zu fixieren.</translation>
    </message>
    <message>
        <source>This region has no texture yet: paste one from the Textures panel.</source>
        <translation>Dieser Bereich hat noch keine Textur: Legen Sie eine aus dem Texturen-Bedienfeld auf.</translation>
    </message>
    <message>
        <source>Pinpoint cancelled.</source>
        <translation>Punktgenaues Fixieren abgebrochen.</translation>
    </message>
    <message>
        <source>%1° (15° steps)</source>
        <translation>%1° (15°-Schritte)</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>scale %1</source>
        <translation>Maßstab %1</translation>
    </message>
    <message>
        <source>pin (%1, %2)</source>
        <translation>Fixpunkt (%1, %2)</translation>
    </message>
</context>
<context>
    <name>ts::TextureTransformPanel</name>
    <message>
        <source>Pin (image)</source>
        <translation>Fixpunkt (Bild)</translation>
    </message>
    <message>
        <source>Pin (texture)</source>
        <translation>Fixpunkt (Textur)</translation>
    </message>
    <message>
        <source>Tile size</source>
        <translation>Kachelgröße</translation>
    </message>
    <message>
        <source>Rotation</source>
        <translation>Drehung</translation>
    </message>
    <message>
        <source>Wrap</source>
        <translation>Rand</translation>
    </message>
    <message>
        <source>Mapping</source>
        <translation>Zuordnung</translation>
    </message>
    <message>
        <source>x of the image point that shows the pinned texture point, in image pixels</source>
        <translation>x des Bildpunkts, der den fixierten Texturpunkt zeigt, in Bildpixeln</translation>
    </message>
    <message>
        <source>y of the image point that shows the pinned texture point, in image pixels</source>
        <translation>y des Bildpunkts, der den fixierten Texturpunkt zeigt, in Bildpixeln</translation>
    </message>
    <message>
        <source>s of the texture point shown at the pin, in texture pixels</source>
        <translation>s des Texturpunkts am Fixpunkt, in Texturpixeln</translation>
    </message>
    <message>
        <source>t of the texture point shown at the pin, in texture pixels</source>
        <translation>t des Texturpunkts am Fixpunkt, in Texturpixeln</translation>
    </message>
    <message>
        <source>How wide one tile of the texture is on the object where it faces you, in image pixels</source>
        <translation>Wie breit eine Kachel der Textur auf dem Gegenstand ist, wo er Ihnen zugewandt ist, in Bildpixeln</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Counter-clockwise turn of the texture about the pin</source>
        <translation>Drehung der Textur gegen den Uhrzeigersinn um den Fixpunkt</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Repeat</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>Mirror</source>
        <translation>Spiegeln</translation>
    </message>
    <message>
        <source>Clamp</source>
        <translation>Rand fortsetzen</translation>
    </message>
    <message>
        <source>Propagate from the pin</source>
        <translation>Vom Fixpunkt ausbreiten</translation>
    </message>
    <message>
        <source>Global (least squares)</source>
        <translation>Gesamt (kleinste Quadrate)</translation>
    </message>
    <message>
        <source>Propagate: the paper&apos;s method, spreading from the pin. Global: all pixels at once, so that the error does not pile up far from the pin.</source>
        <translation>Ausbreiten: die Methode des Fachartikels, vom Fixpunkt aus. Gesamt: alle Pixel auf einmal, sodass sich der Fehler fern vom Fixpunkt nicht aufsummiert.</translation>
    </message>
    <message>
        <source>Select a region with a texture to set its pin, scale and rotation here.</source>
        <translation>Wählen Sie einen Bereich mit Textur aus, um hier seinen Fixpunkt, Maßstab und seine Drehung einzustellen.</translation>
    </message>
    <message>
        <source>%1 has no texture: paste one from the Textures panel.</source>
        <translation>%1 hat keine Textur: Legen Sie eine aus dem Texturen-Bedienfeld auf.</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; on %2</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; auf %2</translation>
    </message>
    <message>
        <source>The pin must be inside the region.</source>
        <translation>Der Fixpunkt muss innerhalb des Bereichs liegen.</translation>
    </message>
</context>
<context>
    <name>ts::WelcomePage</name>
    <message>
        <source>Welcome to TexSketch</source>
        <translation>Willkommen bei TexSketch</translation>
    </message>
    <message>
        <source>Paste a texture onto an object in a photo so that it follows the object&apos;s shape. Or drop a photo anywhere on this window.</source>
        <translation>Legen Sie eine Textur so auf einen Gegenstand in einem Foto, dass sie seiner Form folgt. Oder ziehen Sie ein Foto irgendwohin in dieses Fenster.</translation>
    </message>
    <message>
        <source>1. Outline</source>
        <translation>1. Umriss</translation>
    </message>
    <message>
        <source>Draw around the object with the Silhouette tool (S).</source>
        <translation>Umfahren Sie den Gegenstand mit dem Werkzeug Silhouette (S).</translation>
    </message>
    <message>
        <source>2. Shape</source>
        <translation>2. Form</translation>
    </message>
    <message>
        <source>Place the outline on a shape palette, and add normal strokes (B) where it bends.</source>
        <translation>Legen Sie den Umriss auf eine Formpalette und fügen Sie Normalenstriche (B) hinzu, wo er sich biegt.</translation>
    </message>
    <message>
        <source>3. Texture</source>
        <translation>3. Textur</translation>
    </message>
    <message>
        <source>Drop a texture on it, then move, turn and size it with the Texture tool (T).</source>
        <translation>Ziehen Sie eine Textur darauf und verschieben, drehen und skalieren Sie sie mit dem Werkzeug Textur (T).</translation>
    </message>
    <message>
        <source>Open the Demo</source>
        <translation>Demo öffnen</translation>
    </message>
    <message>
        <source>A photo with a ball and a can, outlined and shaped, to try each tool on</source>
        <translation>Ein Foto mit einem Ball und einer Dose, umrissen und geformt, um jedes Werkzeug auszuprobieren</translation>
    </message>
    <message>
        <source>Start from the Demo Photo</source>
        <translation>Mit dem Demofoto beginnen</translation>
    </message>
    <message>
        <source>The demo&apos;s photo alone, to follow the user guide step by step</source>
        <translation>Nur das Foto der Demo, um dem Benutzerhandbuch Schritt für Schritt zu folgen</translation>
    </message>
    <message>
        <source>New from Image…</source>
        <translation>Neu aus Bild…</translation>
    </message>
    <message>
        <source>Open Project…</source>
        <translation>Projekt öffnen…</translation>
    </message>
    <message>
        <source>Recent</source>
        <translation>Zuletzt verwendet</translation>
    </message>
    <message>
        <source>Projects and photos you open will be listed here.</source>
        <translation>Projekte und Fotos, die Sie öffnen, erscheinen hier.</translation>
    </message>
</context>
</TS>
