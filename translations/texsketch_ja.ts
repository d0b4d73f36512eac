<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja_JP" sourcelanguage="en">
<context>
    <name>Commands</name>
    <message>
        <source>Snap split to edges</source>
        <translation>分割線をエッジに吸着</translation>
    </message>
    <message>
        <source>Snap outline to edges</source>
        <translation>輪郭をエッジに吸着</translation>
    </message>
    <message>
        <source>Add region</source>
        <translation>領域を追加</translation>
    </message>
    <message>
        <source>Delete region</source>
        <translation>領域を削除</translation>
    </message>
    <message>
        <source>Move region down</source>
        <translation>領域を下へ移動</translation>
    </message>
    <message>
        <source>Move region up</source>
        <translation>領域を上へ移動</translation>
    </message>
    <message>
        <source>Rename region</source>
        <translation>領域の名前を変更</translation>
    </message>
    <message>
        <source>Show region</source>
        <translation>領域を表示</translation>
    </message>
    <message>
        <source>Hide region</source>
        <translation>領域を非表示</translation>
    </message>
    <message>
        <source>Edit silhouette</source>
        <translation>シルエットを編集</translation>
    </message>
    <message>
        <source>Change split gap</source>
        <translation>分割線の段差を変更</translation>
    </message>
    <message>
        <source>Use silhouette as contour</source>
        <translation>シルエットを輪郭線として使用</translation>
    </message>
    <message>
        <source>Stop using silhouette as contour</source>
        <translation>シルエットを輪郭線として使用しない</translation>
    </message>
    <message>
        <source>Change stroke reach</source>
        <translation>ストロークの影響範囲を変更</translation>
    </message>
    <message>
        <source>Change depth</source>
        <translation>奥行きを変更</translation>
    </message>
    <message>
        <source>Change texture mapping</source>
        <translation>テクスチャのマッピングを変更</translation>
    </message>
    <message>
        <source>Change blending</source>
        <translation>合成を変更</translation>
    </message>
    <message>
        <source>Import texture</source>
        <translation>テクスチャを読み込み</translation>
    </message>
    <message>
        <source>Remove texture</source>
        <translation>テクスチャを削除</translation>
    </message>
    <message>
        <source>Remove palette placement</source>
        <translation>パレット上の配置を削除</translation>
    </message>
    <message>
        <source>Move palette placement</source>
        <translation>パレット上の配置を移動</translation>
    </message>
    <message>
        <source>Place on palette</source>
        <translation>パレットに配置</translation>
    </message>
    <message>
        <source>Scale palette placement</source>
        <translation>パレット上の配置を拡大・縮小</translation>
    </message>
    <message>
        <source>Rotate palette placement</source>
        <translation>パレット上の配置を回転</translation>
    </message>
    <message>
        <source>Add normal stroke</source>
        <translation>法線ストロークを追加</translation>
    </message>
    <message>
        <source>Delete split</source>
        <translation>分割線を削除</translation>
    </message>
    <message>
        <source>Delete stroke</source>
        <translation>ストロークを削除</translation>
    </message>
    <message>
        <source>Clear far side</source>
        <translation>奥側の指定を解除</translation>
    </message>
    <message>
        <source>Mark far side</source>
        <translation>奥側を指定</translation>
    </message>
    <message>
        <source>Change texture</source>
        <translation>テクスチャを変更</translation>
    </message>
    <message>
        <source>Move texture</source>
        <translation>テクスチャを移動</translation>
    </message>
    <message>
        <source>Shift texture</source>
        <translation>テクスチャをずらす</translation>
    </message>
    <message>
        <source>Scale texture</source>
        <translation>テクスチャを拡大・縮小</translation>
    </message>
    <message>
        <source>Rotate texture</source>
        <translation>テクスチャを回転</translation>
    </message>
    <message>
        <source>Change texture wrap</source>
        <translation>テクスチャの端の処理を変更</translation>
    </message>
    <message>
        <source>Paste texture</source>
        <translation>テクスチャを貼り付け</translation>
    </message>
    <message>
        <source>Pin texture</source>
        <translation>テクスチャをピン留め</translation>
    </message>
    <message>
        <source>Move silhouette point</source>
        <translation>シルエットの点を移動</translation>
    </message>
    <message>
        <source>Draw silhouette</source>
        <translation>シルエットを描画</translation>
    </message>
    <message>
        <source>Add split</source>
        <translation>分割線を追加</translation>
    </message>
    <message>
        <source>Move stroke point</source>
        <translation>ストロークの点を移動</translation>
    </message>
    <message>
        <source>Move stroke</source>
        <translation>ストロークを移動</translation>
    </message>
    <message>
        <source>Move split point</source>
        <translation>分割線の点を移動</translation>
    </message>
    <message>
        <source>Move split</source>
        <translation>分割線を移動</translation>
    </message>
    <message>
        <source>Delete stroke point</source>
        <translation>ストロークの点を削除</translation>
    </message>
    <message>
        <source>Delete split point</source>
        <translation>分割線の点を削除</translation>
    </message>
    <message>
        <source>Delete silhouette point</source>
        <translation>シルエットの点を削除</translation>
    </message>
    <message>
        <source>There is no such region.</source>
        <translation>その領域はありません。</translation>
    </message>
    <message>
        <source>The region has no such split.</source>
        <translation>領域にその分割線はありません。</translation>
    </message>
    <message>
        <source>The silhouette has no such point.</source>
        <translation>シルエットにその点はありません。</translation>
    </message>
    <message>
        <source>A silhouette keeps at least three points; delete the region instead.</source>
        <translation>シルエットには少なくとも 3 つの点が必要です。代わりに領域を削除してください。</translation>
    </message>
    <message>
        <source>The split has no far side.</source>
        <translation>分割線に奥側が指定されていません。</translation>
    </message>
    <message>
        <source>Open a photo first.</source>
        <translation>先に写真を開いてください。</translation>
    </message>
    <message>
        <source>Select a region first: draw a silhouette around an object.</source>
        <translation>先に領域を選択してください。物体の周りにシルエットを描きます。</translation>
    </message>
    <message>
        <source>The region has no pixels inside the image.</source>
        <translation>領域の中に画像内のピクセルがありません。</translation>
    </message>
    <message>
        <source>Click inside the region to pin the texture there.</source>
        <translation>領域の内側をクリックして、そこにテクスチャをピン留めします。</translation>
    </message>
    <message>
        <source>Drop the texture inside the region.</source>
        <translation>テクスチャを領域の内側にドロップしてください。</translation>
    </message>
    <message>
        <source>There is no texture &quot;%1&quot;.</source>
        <translation>テクスチャ「%1」はありません。</translation>
    </message>
</context>
<context>
    <name>DocumentPipeline</name>
    <message>
        <source>Computing %1…</source>
        <translation>%1 を計算中…</translation>
    </message>
</context>
<context>
    <name>Export</name>
    <message>
        <source>the file written cannot be read back (the disk may be full)</source>
        <translation>書き出したファイルを読み戻せません (ディスクがいっぱいの可能性があります)</translation>
    </message>
    <message>
        <source>the file written lacks part %1 (the disk may be full)</source>
        <translation>書き出したファイルにパート %1 がありません (ディスクがいっぱいの可能性があります)</translation>
    </message>
    <message>
        <source>part %1 of the file written has the wrong size</source>
        <translation>書き出したファイルのパート %1 のサイズが正しくありません</translation>
    </message>
    <message>
        <source>part %1 of the file written cannot be read back (the disk may be full)</source>
        <translation>書き出したファイルのパート %1 を読み戻せません (ディスクがいっぱいの可能性があります)</translation>
    </message>
    <message>
        <source>TIFF has no layer opacity: each region&apos;s opacity is applied to its pixels, and hidden regions are left clear. The first page is the finished picture.</source>
        <translation>TIFF にはレイヤーの不透明度がないため、各領域の不透明度はピクセルに適用され、非表示の領域は透明になります。最初のページが完成画像です。</translation>
    </message>
    <message>
        <source>Photoshop documents hold at most 30 000 pixels a side.</source>
        <translation>Photoshop ドキュメントの一辺は最大 30 000 ピクセルです。</translation>
    </message>
    <message>
        <source>Each layer is a full-size part in linear light; most image viewers show only the first, the finished picture.</source>
        <translation>各レイヤーはリニアな光の値を持つ原寸のパートです。多くの画像ビューアーは最初のパート (完成画像) だけを表示します。</translation>
    </message>
    <message>
        <source>The layers are too large for a Photoshop document (over 4 GB). Export them as OpenRaster (.ora) or TIFF (.tif) instead.</source>
        <translation>レイヤーが Photoshop ドキュメントには大きすぎます (4 GB 超)。代わりに OpenRaster (.ora) か TIFF (.tif) で書き出してください。</translation>
    </message>
    <message>
        <source>A Photoshop document holds at most 30 000 pixels a side, and this picture is %1 × %2. Export the layers as OpenRaster (.ora) or TIFF (.tif) instead.</source>
        <translation>Photoshop ドキュメントの一辺は最大 30 000 ピクセルですが、この画像は %1 × %2 です。代わりにレイヤーを OpenRaster (.ora) か TIFF (.tif) で書き出してください。</translation>
    </message>
    <message>
        <source>There is no image to export.</source>
        <translation>書き出す画像がありません。</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: unsupported format (use .png, .jpg, .tif or .exr)</source>
        <translation>「%1」: 対応していない形式です (.png、.jpg、.tif、.exr を使用してください)</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: unsupported layered format (use .psd, .tif, .ora or .exr)</source>
        <translation>「%1」: 対応していないレイヤー形式です (.psd、.tif、.ora、.exr を使用してください)</translation>
    </message>
    <message>
        <source>There is no region &quot;%1&quot;.</source>
        <translation>領域「%1」はありません。</translation>
    </message>
    <message>
        <source>Choose at least one map to export.</source>
        <translation>書き出すマップを 1 つ以上選んでください。</translation>
    </message>
    <message>
        <source>Region &quot;%1&quot; has no texture, so it has no uv map.</source>
        <translation>領域「%1」にはテクスチャがないため、UV マップはありません。</translation>
    </message>
    <message>
        <source>Region &quot;%1&quot; could not be computed.</source>
        <translation>領域「%1」を計算できませんでした。</translation>
    </message>
    <message>
        <source>cannot replace the maps: %1</source>
        <translation>マップを置き換えられません: %1</translation>
    </message>
</context>
<context>
    <name>ImageFile</name>
    <message>
        <source>&quot;%1&quot;: %2</source>
        <translation>「%1」: %2</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: the file is larger than the limit of %2 MB</source>
        <translation>「%1」: ファイルが上限の %2 MB を超えています</translation>
    </message>
</context>
<context>
    <name>RegionItem</name>
    <message>
        <source>gap %1</source>
        <translation>段差 %1</translation>
    </message>
    <message>
        <source>far</source>
        <translation>奥</translation>
    </message>
</context>
<context>
    <name>RegionsPanel</name>
    <message>
        <source>Left side</source>
        <translation>左側</translation>
    </message>
    <message>
        <source>Upper side</source>
        <translation>上側</translation>
    </message>
    <message>
        <source>Right side</source>
        <translation>右側</translation>
    </message>
    <message>
        <source>Lower side</source>
        <translation>下側</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Paste textures onto objects in photos by sketching their shape.</source>
        <translation>形をスケッチして、写真の中の物体にテクスチャを貼り付けます。</translation>
    </message>
    <message>
        <source>Show the editor in language &lt;code&gt; (%1) this time.</source>
        <translation>今回はエディターを言語 &lt;code&gt; (%1) で表示します。</translation>
    </message>
    <message>
        <source>An image or .tsk project to open.</source>
        <translation>開く画像または .tsk プロジェクト。</translation>
    </message>
</context>
<context>
    <name>ts::CanvasView</name>
    <message>
        <source>Open a photo to begin: File ▸ New from Image (Ctrl+N), or drop a photo here.</source>
        <translation>まず写真を開きます: ファイル ▸ 画像から新規作成 (Ctrl+N)、またはここに写真をドロップしてください。</translation>
    </message>
    <message>
        <source>Outline the object to texture: with the Silhouette tool (S), click around it, or drag around it. The outline follows the photo&apos;s edges.</source>
        <translation>テクスチャを貼る物体の輪郭を描きます: シルエットツール (S) で物体の周りをクリックするか、周りをドラッグします。輪郭は写真のエッジに沿います。</translation>
    </message>
</context>
<context>
    <name>ts::DepthPanel</name>
    <message>
        <source>Perspective</source>
        <translation>遠近法</translation>
    </message>
    <message>
        <source>Make the texture shrink with distance, from the relative depths below</source>
        <translation>下の相対的な奥行きから、遠くほどテクスチャを小さくします</translation>
    </message>
    <message>
        <source>Nearest</source>
        <translation>最も手前</translation>
    </message>
    <message>
        <source>Furthest</source>
        <translation>最も奥</translation>
    </message>
    <message>
        <source>Distance from the eye to the nearest point of the object, relative to the distance to the picture plane (1: on the plane; 2: twice as far)</source>
        <translation>目から物体の最も手前の点までの距離。画面までの距離に対する比率です (1: 画面上、2: 2 倍遠い)</translation>
    </message>
    <message>
        <source>Distance from the eye to the furthest point of the object, relative to the distance to the picture plane (1: on the plane; 2: twice as far)</source>
        <translation>目から物体の最も奥の点までの距離。画面までの距離に対する比率です (1: 画面上、2: 2 倍遠い)</translation>
    </message>
    <message>
        <source>×</source>
        <translation>×</translation>
    </message>
    <message>
        <source>Mark the nearest and furthest points</source>
        <translation>最も手前と最も奥の点を表示</translation>
    </message>
    <message>
        <source>Depth not estimated yet.</source>
        <translation>奥行きはまだ推定されていません。</translation>
    </message>
    <message>
        <source>Estimated depth: nearest %1 px at (%2, %3), furthest %4 px at (%5, %6).</source>
        <translation>推定した奥行き: 最も手前 %1 px (%2, %3)、最も奥 %4 px (%5, %6)。</translation>
    </message>
    <message>
        <source>Furthest ×%1</source>
        <translation>最も奥 ×%1</translation>
    </message>
    <message>
        <source>Nearest ×%1</source>
        <translation>最も手前 ×%1</translation>
    </message>
</context>
<context>
    <name>ts::Document</name>
    <message>
        <source>Untitled</source>
        <translation>名称未設定</translation>
    </message>
</context>
<context>
    <name>ts::DocumentPipeline</name>
    <message>
        <source>Stopped</source>
        <translation>停止しました</translation>
    </message>
</context>
<context>
    <name>ts::ExportDialog</name>
    <message>
        <source>Normals</source>
        <translation>法線</translation>
    </message>
    <message>
        <source>Depth</source>
        <translation>奥行き</translation>
    </message>
    <message>
        <source>Texture coordinates (uv)</source>
        <translation>テクスチャ座標 (UV)</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>書き出し</translation>
    </message>
    <message>
        <source>Flattened image (PNG, JPEG, TIFF, EXR)</source>
        <translation>統合した画像 (PNG、JPEG、TIFF、EXR)</translation>
    </message>
    <message>
        <source>Layers for GIMP, Krita and Photoshop (PSD, TIFF, OpenRaster, EXR)</source>
        <translation>GIMP・Krita・Photoshop 用のレイヤー (PSD、TIFF、OpenRaster、EXR)</translation>
    </message>
    <message>
        <source>Maps of a region (normals, depth, uv)</source>
        <translation>領域のマップ (法線、奥行き、UV)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>参照…</translation>
    </message>
    <message>
        <source>JPEG quality:</source>
        <translation>JPEG の画質:</translation>
    </message>
    <message>
        <source>The photo is the bottom layer; each region is a layer named after it.</source>
        <translation>写真が一番下のレイヤーになり、各領域はその名前のレイヤーになります。</translation>
    </message>
    <message>
        <source>OpenGL (y up)</source>
        <translation>OpenGL (y が上)</translation>
    </message>
    <message>
        <source>DirectX (y down)</source>
        <translation>DirectX (y が下)</translation>
    </message>
    <message>
        <source>OpenEXR, 32-bit float</source>
        <translation>OpenEXR、32 ビット浮動小数点</translation>
    </message>
    <message>
        <source>PNG, 16-bit</source>
        <translation>PNG、16 ビット</translation>
    </message>
    <message>
        <source>Region:</source>
        <translation>領域:</translation>
    </message>
    <message>
        <source>Maps:</source>
        <translation>マップ:</translation>
    </message>
    <message>
        <source>Normal map:</source>
        <translation>法線マップ:</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>形式:</translation>
    </message>
    <message>
        <source>Export:</source>
        <translation>書き出す内容:</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>ファイル:</translation>
    </message>
    <message>
        <source>Photoshop (*.psd);;Layered TIFF (*.tif *.tiff);;OpenRaster (*.ora);;Multi-part OpenEXR (*.exr)</source>
        <translation>Photoshop (*.psd);;レイヤー付き TIFF (*.tif *.tiff);;OpenRaster (*.ora);;マルチパート OpenEXR (*.exr)</translation>
    </message>
    <message>
        <source>Maps (*.exr *.png)</source>
        <translation>マップ (*.exr *.png)</translation>
    </message>
    <message>
        <source>PNG (*.png);;JPEG (*.jpg *.jpeg);;TIFF (*.tif *.tiff);;OpenEXR (*.exr)</source>
        <translation>PNG (*.png);;JPEG (*.jpg *.jpeg);;TIFF (*.tif *.tiff);;OpenEXR (*.exr)</translation>
    </message>
    <message>
        <source>Export To</source>
        <translation>書き出し先</translation>
    </message>
    <message>
        <source>Each map goes to its own file next to this one, e.g. %1.</source>
        <translation>各マップはこのファイルの隣に別々のファイルとして保存されます (例: %1)。</translation>
    </message>
    <message>
        <source>Choose a file to export to.</source>
        <translation>書き出し先のファイルを選んでください。</translation>
    </message>
    <message>
        <source>Use a file name ending in .png, .jpg, .tif or .exr.</source>
        <translation>末尾が .png、.jpg、.tif、.exr のファイル名にしてください。</translation>
    </message>
    <message>
        <source>Use a file name ending in .psd, .tif, .ora or .exr.</source>
        <translation>末尾が .psd、.tif、.ora、.exr のファイル名にしてください。</translation>
    </message>
</context>
<context>
    <name>ts::LightControl</name>
    <message>
        <source>Drag to move the light of the clay view</source>
        <translation>ドラッグしてクレイ表示のライトを動かします</translation>
    </message>
</context>
<context>
    <name>ts::MainWindow</name>
    <message>
        <source>About TexSketch</source>
        <translation>TexSketch について</translation>
    </message>
    <message>
        <source>&lt;h3&gt;TexSketch %1&lt;/h3&gt;&lt;p&gt;Paste textures onto objects in photos and drawings, following the shape you sketch.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;TexSketch %1&lt;/h3&gt;&lt;p&gt;スケッチした形に沿って、写真や絵の中の物体にテクスチャを貼り付けます。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>ファイル(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>編集(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>表示(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>ヘルプ(&amp;H)</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>ズームイン(&amp;I)</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>ズームアウト(&amp;O)</translation>
    </message>
    <message>
        <source>&amp;Fit to Window</source>
        <translation>ウィンドウに合わせる(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Actual Pixels</source>
        <translation>ピクセル等倍(&amp;A)</translation>
    </message>
    <message>
        <source>Show &amp;Result Only</source>
        <translation>結果のみ表示(&amp;R)</translation>
    </message>
    <message>
        <source>Hides outlines, strokes, markers and overlays to show the picture as it will be exported.</source>
        <translation>輪郭、ストローク、マーカー、オーバーレイを隠して、書き出される画像を表示します。</translation>
    </message>
    <message>
        <source>&amp;User Guide</source>
        <translation>ユーザーガイド(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;About TexSketch</source>
        <translation>TexSketch について(&amp;A)</translation>
    </message>
    <message>
        <source>TexSketch User Guide</source>
        <translation>TexSketch ユーザーガイド</translation>
    </message>
    <message>
        <source>Regions</source>
        <translation>領域</translation>
    </message>
    <message>
        <source>Undo History</source>
        <translation>ヒストリー</translation>
    </message>
    <message>
        <source>&lt;original&gt;</source>
        <translation>&lt;元の状態&gt;</translation>
    </message>
    <message>
        <source>%1%</source>
        <translation>%1%</translation>
    </message>
    <message>
        <source>Open a photo with File ▸ New from Image, or drop one here.</source>
        <translation>ファイル ▸ 画像から新規作成で写真を開くか、ここに写真をドロップしてください。</translation>
    </message>
    <message>
        <source>x %1, y %2</source>
        <translation>x %1、y %2</translation>
    </message>
    <message>
        <source>Showing the result only. Press H to show outlines and strokes again.</source>
        <translation>結果のみを表示しています。H キーで輪郭とストロークを再表示します。</translation>
    </message>
    <message>
        <source>Outlines and strokes are shown.</source>
        <translation>輪郭とストロークを表示しています。</translation>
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
        <translation>法線の粗いプレビューを表示しています…</translation>
    </message>
    <message>
        <source>Region “%1”: the texture&apos;s pin is outside the region, so the texture is pinned at the nearest inside point (%2, %3).</source>
        <translation>領域「%1」: テクスチャのピンが領域の外にあるため、領域内の最も近い点 (%2, %3) にピン留めしています。</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Stop computing; what is shown stays</source>
        <translation>計算を停止します。表示中の内容はそのまま残ります</translation>
    </message>
    <message>
        <source>Show &amp;Normals</source>
        <translation>法線を表示(&amp;N)</translation>
    </message>
    <message>
        <source>Show Texture &amp;Distortion</source>
        <translation>テクスチャの歪みを表示(&amp;D)</translation>
    </message>
    <message>
        <source>Heat map of how far the texture is from lying flat on the surface: blue none, red a quarter off</source>
        <translation>テクスチャが表面にどれだけ平らに乗っていないかのヒートマップ: 青はずれなし、赤は 4 分の 1 のずれ</translation>
    </message>
    <message>
        <source>Normals as &amp;Colours</source>
        <translation>法線をカラーで表示(&amp;C)</translation>
    </message>
    <message>
        <source>Normals as C&amp;lay</source>
        <translation>法線をクレイで表示(&amp;L)</translation>
    </message>
    <message>
        <source>Lights the clay preview of the shape (View ▸ Show Normals). It does not change the picture: for that, set Photo&apos;s light in Regions.</source>
        <translation>形状のクレイプレビュー (表示 ▸ 法線を表示) を照らします。画像は変わりません。画像の陰影は「領域」パネルの「写真の陰影」で設定します。</translation>
    </message>
    <message>
        <source>Clay Preview Light</source>
        <translation>クレイプレビューのライト</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>元に戻す(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>元に戻す: %1(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>やり直し(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>やり直し: %1(&amp;R)</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.tif *.tiff *.exr *.bmp *.webp *.tga);;All files (*)</source>
        <translation>画像 (*.png *.jpg *.jpeg *.tif *.tiff *.exr *.bmp *.webp *.tga);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>TexSketch projects (*.tsk)</source>
        <translation>TexSketch プロジェクト (*.tsk)</translation>
    </message>
    <message>
        <source>&amp;New from Image…</source>
        <translation>画像から新規作成(&amp;N)…</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>開く(&amp;O)…</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>最近使ったファイル(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>保存(&amp;S)</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>名前を付けて保存(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;Export…</source>
        <translation>書き出し(&amp;E)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>終了(&amp;Q)</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>名称未設定</translation>
    </message>
    <message>
        <source>New Project from Image</source>
        <translation>画像から新規プロジェクト</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>開く</translation>
    </message>
    <message>
        <source>Could not open the file.

%1</source>
        <translation>ファイルを開けませんでした。

%1</translation>
    </message>
    <message>
        <source>Opened %1 (%2 × %3 pixels)</source>
        <translation>%1 を開きました (%2 × %3 ピクセル)</translation>
    </message>
    <message>
        <source>Save Project As</source>
        <translation>名前を付けてプロジェクトを保存</translation>
    </message>
    <message>
        <source>Could not save the project. Your work is still open and nothing was changed on the disk. If the folder is full or read-only, save to another place.

%1</source>
        <translation>プロジェクトを保存できませんでした。作業内容は開いたままで、ディスク上のファイルは何も変更されていません。フォルダーの空きがないか読み取り専用の場合は、別の場所に保存してください。

%1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 を保存しました</translation>
    </message>
    <message>
        <source>Exporting…</source>
        <translation>書き出し中…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>キャンセル</translation>
    </message>
    <message>
        <source>Export cancelled; nothing was written.</source>
        <translation>書き出しをキャンセルしました。何も書き込まれていません。</translation>
    </message>
    <message>
        <source>Could not export.

%1</source>
        <translation>書き出せませんでした。

%1</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 を書き出しました</translation>
    </message>
    <message>
        <source>Save the changes to “%1” before closing?</source>
        <translation>閉じる前に「%1」の変更を保存しますか?</translation>
    </message>
    <message>
        <source>Unsaved Changes</source>
        <translation>未保存の変更</translation>
    </message>
    <message>
        <source>Clear List</source>
        <translation>リストを消去</translation>
    </message>
    <message>
        <source>Could not write a recovery copy: %1</source>
        <translation>復元用のコピーを書き込めませんでした: %1</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>名称未設定</translation>
    </message>
    <message>
        <source>TexSketch did not close properly. Unsaved work on “%1” from %2 was kept.

Restore it? If you discard it, it is deleted.</source>
        <translation>TexSketch は正常に終了しませんでした。「%1」の未保存の作業 (%2) が保持されています。

復元しますか? 破棄すると削除されます。</translation>
    </message>
    <message>
        <source>Recover Unsaved Work</source>
        <translation>未保存の作業の復元</translation>
    </message>
    <message>
        <source>&amp;Restore</source>
        <translation>復元(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Discard</source>
        <translation>破棄(&amp;D)</translation>
    </message>
    <message>
        <source>The recovery copy cannot be read, so it was deleted.

%1</source>
        <translation>復元用のコピーを読み込めないため、削除しました。

%1</translation>
    </message>
    <message>
        <source>Restored the work from %1; save it to keep it.</source>
        <translation>%1 の作業を復元しました。残すには保存してください。</translation>
    </message>
    <message>
        <source>Textures</source>
        <translation>テクスチャ</translation>
    </message>
    <message>
        <source>Drop the texture on a region.</source>
        <translation>テクスチャを領域の上にドロップしてください。</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>ツール(&amp;T)</translation>
    </message>
    <message>
        <source>Tools</source>
        <translation>ツール</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>&amp;Magnetic Outlines</source>
        <translation>マグネット輪郭(&amp;M)</translation>
    </message>
    <message>
        <source>Magnetic outlines (M): silhouettes and splits follow the photo&apos;s edges. Hold Ctrl for a straight segment.</source>
        <translation>マグネット輪郭 (M): シルエットと分割線が写真のエッジに沿います。Ctrl キーを押すと直線になります。</translation>
    </message>
    <message>
        <source>Snap &amp;Outline to Edges</source>
        <translation>輪郭をエッジに吸着(&amp;O)</translation>
    </message>
    <message>
        <source>Moves the selected region&apos;s outline onto the photo&apos;s nearest strong edges.</source>
        <translation>選択した領域の輪郭を、写真の最も近い強いエッジに移動します。</translation>
    </message>
    <message>
        <source>Snap S&amp;plit to Edges</source>
        <translation>分割線をエッジに吸着(&amp;P)</translation>
    </message>
    <message>
        <source>Moves the selected split onto the photo&apos;s nearest strong edge (a crease).</source>
        <translation>選択した分割線を、写真の最も近い強いエッジ (折り目) に移動します。</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Snap within </source>
        <translation>吸着範囲 </translation>
    </message>
    <message>
        <source>How far Snap Outline to Edges and Snap Split to Edges may move a line, in image pixels.</source>
        <translation>「輪郭をエッジに吸着」と「分割線をエッジに吸着」で線を動かせる距離 (画像のピクセル単位)。</translation>
    </message>
    <message>
        <source>Shape Palettes</source>
        <translation>形状パレット</translation>
    </message>
    <message>
        <source>Texture Transform</source>
        <translation>テクスチャの変形</translation>
    </message>
    <message>
        <source>Depth</source>
        <translation>奥行き</translation>
    </message>
    <message>
        <source>Silhouettes and splits follow the photo&apos;s edges.</source>
        <translation>シルエットと分割線が写真のエッジに沿います。</translation>
    </message>
    <message>
        <source>Silhouettes and splits are drawn freely.</source>
        <translation>シルエットと分割線を自由に描きます。</translation>
    </message>
    <message>
        <source>Select a region&apos;s split first (Select tool, click the split).</source>
        <translation>先に領域の分割線を選択してください (選択ツールで分割線をクリック)。</translation>
    </message>
    <message>
        <source>Select a region first: its outline will snap to the photo&apos;s edges.</source>
        <translation>先に領域を選択してください。その輪郭が写真のエッジに吸着します。</translation>
    </message>
    <message>
        <source>&quot;%1&quot; has no split to snap.</source>
        <translation>「%1」には吸着させる分割線がありません。</translation>
    </message>
    <message>
        <source>Select the split to snap (Select tool, click the split).</source>
        <translation>吸着させる分割線を選択してください (選択ツールで分割線をクリック)。</translation>
    </message>
    <message>
        <source>Finding the photo&apos;s edges…</source>
        <translation>写真のエッジを検出しています…</translation>
    </message>
    <message>
        <source>No outline was found along the photo&apos;s edges here; nothing changed.</source>
        <translation>ここでは写真のエッジに沿った輪郭が見つかりませんでした。何も変更していません。</translation>
    </message>
    <message>
        <source>Snapped to the photo&apos;s edges (moved up to %1 px). Undo restores the line as drawn.</source>
        <translation>写真のエッジに吸着しました (最大 %1 px 移動)。元に戻すと描いたとおりの線に戻ります。</translation>
    </message>
    <message>
        <source>%1: normal (%2, %3, %4)</source>
        <translation>%1: 法線 (%2, %3, %4)</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>環境設定(&amp;P)…</translation>
    </message>
    <message>
        <source>Re&amp;vert</source>
        <translation>復帰(&amp;V)</translation>
    </message>
    <message>
        <source>Go back to the project as it was last saved</source>
        <translation>最後に保存した状態のプロジェクトに戻します</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>閉じる(&amp;C)</translation>
    </message>
    <message>
        <source>Closed</source>
        <translation>閉じました</translation>
    </message>
    <message>
        <source>Go back to “%1” as it was last saved? The changes since then cannot be undone afterwards.</source>
        <translation>「%1」を最後に保存した状態に戻しますか? それ以降の変更は、あとで元に戻せません。</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>復帰</translation>
    </message>
    <message>
        <source>Could not read the saved project, so your work stays as it is.

%1</source>
        <translation>保存したプロジェクトを読み込めなかったため、作業はそのまま残しています。

%1</translation>
    </message>
    <message>
        <source>Reverted to %1 as saved</source>
        <translation>保存時の %1 に戻しました</translation>
    </message>
    <message>
        <source>Could not open the demo: there is no room for it in the temporary folder.</source>
        <translation>デモを開けませんでした: 一時フォルダーに空きがありません。</translation>
    </message>
    <message>
        <source>Could not open the demo.

%1</source>
        <translation>デモを開けませんでした。

%1</translation>
    </message>
    <message>
        <source>The demo: a ball and a can, outlined and shaped. Try each tool on them.</source>
        <translation>デモ: 輪郭と形状を付けたボールと缶です。各ツールを試してみてください。</translation>
    </message>
    <message>
        <source>The demo photo: follow Help ▸ User Guide from its first step.</source>
        <translation>デモの写真です: ヘルプ ▸ ユーザーガイドの最初の手順から進めてください。</translation>
    </message>
</context>
<context>
    <name>ts::NormalStrokeTool</name>
    <message>
        <source>Normal Stroke</source>
        <translation>法線ストローク</translation>
    </message>
    <message>
        <source>Normal stroke: now draw its partner on the convex or concave palette, in the same direction. Esc cancels.</source>
        <translation>法線ストローク: 次に、凸または凹のパレット上に同じ向きで対応するパスを描きます。Esc キーでキャンセルします。</translation>
    </message>
    <message>
        <source>Normal stroke: draw along the object where you know its shape, then draw the partner path on a palette.</source>
        <translation>法線ストローク: 形がわかっている部分に沿って物体の上に描き、次にパレット上に対応するパスを描きます。</translation>
    </message>
    <message>
        <source>Normal stroke cancelled.</source>
        <translation>法線ストロークをキャンセルしました。</translation>
    </message>
    <message>
        <source>The stroke lies outside the image.</source>
        <translation>ストロークが画像の外にあります。</translation>
    </message>
    <message>
        <source>Drag to draw a normal stroke over a region.</source>
        <translation>領域の上をドラッグして法線ストロークを描きます。</translation>
    </message>
    <message>
        <source>The stroke does not pass over any region: draw normal strokes inside a region&apos;s outline.</source>
        <translation>ストロークがどの領域の上も通っていません。法線ストロークは領域の輪郭の内側に描いてください。</translation>
    </message>
    <message>
        <source>The part outside the image was cut off. Now draw its partner on a palette.</source>
        <translation>画像の外の部分は切り取りました。次に、パレット上に対応するパスを描きます。</translation>
    </message>
    <message>
        <source>Now draw its partner on the convex or concave palette (Esc cancels).</source>
        <translation>次に、凸または凹のパレット上に対応するパスを描きます (Esc キーでキャンセル)。</translation>
    </message>
    <message>
        <source>%1 → palette</source>
        <translation>%1 → パレット</translation>
    </message>
</context>
<context>
    <name>ts::PalettePanel</name>
    <message>
        <source>One placement for all subregions</source>
        <translation>すべての部分領域に 1 つの配置</translation>
    </message>
    <message>
        <source>When on, a new placement applies to every subregion without one of its own</source>
        <translation>オンにすると、新しい配置は自分の配置を持たないすべての部分領域に適用されます</translation>
    </message>
    <message>
        <source>Remove Placement</source>
        <translation>配置を削除</translation>
    </message>
    <message>
        <source>Remove the placement of the selected subregion</source>
        <translation>選択した部分領域の配置を削除します</translation>
    </message>
</context>
<context>
    <name>ts::PartnerPathTool</name>
    <message>
        <source>Partner Path</source>
        <translation>パートナーパス</translation>
    </message>
    <message>
        <source>Draw the stroke&apos;s partner on the convex or concave palette, in the same direction. Esc cancels the stroke.</source>
        <translation>凸または凹のパレットに、同じ向きでストロークのパートナーを描きます。Esc でストロークを取り消します。</translation>
    </message>
</context>
<context>
    <name>ts::PlacementTool</name>
    <message>
        <source>Palette Placement</source>
        <translation>パレット上の配置</translation>
    </message>
    <message>
        <source>Press on a palette to place the selected region; drag inside its outline to move it, the square to scale it, the circle to rotate it. Delete removes it.</source>
        <translation>パレットを押すと選択した領域を配置します。輪郭の内側をドラッグすると移動、四角で拡大縮小、円で回転します。Delete で削除します。</translation>
    </message>
</context>
<context>
    <name>ts::PolylineTool</name>
    <message>
        <source>First point placed: click the next points, then double-click or press Enter to end the line; Esc cancels.</source>
        <translation>最初の点を置きました。次の点をクリックし、ダブルクリックか Enter キーで線を終了します。Esc キーでキャンセルします。</translation>
    </message>
</context>
<context>
    <name>ts::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>環境設定</translation>
    </message>
    <message>
        <source>As the system (%1)</source>
        <translation>システムと同じ (%1)</translation>
    </message>
    <message>
        <source>The language of the menus, panels and messages.</source>
        <translation>メニュー、パネル、メッセージの言語です。</translation>
    </message>
    <message>
        <source>No palette: I place it</source>
        <translation>パレットなし: 自分で配置する</translation>
    </message>
    <message>
        <source>The convex palette (a bump)</source>
        <translation>凸パレット (ふくらみ)</translation>
    </message>
    <message>
        <source>The concave palette (a dent)</source>
        <translation>凹パレット (へこみ)</translation>
    </message>
    <message>
        <source>A new outline is placed on this palette at once, as the first guess of its shape; move or remove the placement on the palette.</source>
        <translation>新しい輪郭は、形状の最初の推定としてすぐにこのパレットに配置されます。配置はパレット上で移動したり削除したりできます。</translation>
    </message>
    <message>
        <source>Fast</source>
        <translation>速さ優先</translation>
    </message>
    <message>
        <source>Balanced</source>
        <translation>バランス</translation>
    </message>
    <message>
        <source>Best</source>
        <translation>品質優先</translation>
    </message>
    <message>
        <source>How exactly the shape is solved while you work. Fast answers sooner on large photos; exports are always solved at Best.</source>
        <translation>作業中に形状をどれだけ正確に計算するかです。速さ優先は大きな写真で早く応答します。書き出しは常に品質優先で計算します。</translation>
    </message>
    <message>
        <source> min</source>
        <translation> 分</translation>
    </message>
    <message>
        <source>Never</source>
        <translation>保存しない</translation>
    </message>
    <message>
        <source>How often a recovery copy of unsaved work is kept, for after a crash.</source>
        <translation>クラッシュに備えて、保存していない作業の復旧用コピーを残す間隔です。</translation>
    </message>
    <message>
        <source>The colour around the picture on the canvas.</source>
        <translation>キャンバス上の画像の周りの色です。</translation>
    </message>
    <message>
        <source>Canvas Background</source>
        <translation>キャンバスの背景</translation>
    </message>
    <message>
        <source>How strongly the normals and distortion overlays cover the photo.</source>
        <translation>法線と歪みのオーバーレイが写真をどれだけ覆うかです。</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>言語(&amp;L):</translation>
    </message>
    <message>
        <source>&amp;New outlines start on:</source>
        <translation>新しい輪郭の初期配置(&amp;N):</translation>
    </message>
    <message>
        <source>Shape &amp;quality while working:</source>
        <translation>作業中の形状の品質(&amp;Q):</translation>
    </message>
    <message>
        <source>&amp;Recovery copy every:</source>
        <translation>復旧用コピーの間隔(&amp;R):</translation>
    </message>
    <message>
        <source>Canvas &amp;background:</source>
        <translation>キャンバスの背景(&amp;B):</translation>
    </message>
    <message>
        <source>&amp;Overlay opacity:</source>
        <translation>オーバーレイの不透明度(&amp;O):</translation>
    </message>
</context>
<context>
    <name>ts::RegionsPanel</name>
    <message>
        <source>Add</source>
        <translation>追加</translation>
    </message>
    <message>
        <source>Add a region: draw its silhouette on the canvas</source>
        <translation>領域を追加します: キャンバスにシルエットを描きます</translation>
    </message>
    <message>
        <source>Move the region up (drawn later, on top)</source>
        <translation>領域を上へ移動 (後に描画され、上に重なります)</translation>
    </message>
    <message>
        <source>Move the region down (drawn earlier, below)</source>
        <translation>領域を下へ移動 (先に描画され、下になります)</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>削除</translation>
    </message>
    <message>
        <source>Delete the region</source>
        <translation>領域を削除します</translation>
    </message>
    <message>
        <source>Texture:</source>
        <translation>テクスチャ:</translation>
    </message>
    <message>
        <source>Opacity:</source>
        <translation>不透明度:</translation>
    </message>
    <message>
        <source>Stroke reach:</source>
        <translation>ストロークの影響範囲:</translation>
    </message>
    <message>
        <source>How far a normal stroke reshapes the placed shape, in sizes of the region (1: the whole region; smaller: only near the stroke)</source>
        <translation>法線ストロークが配置した形状を変形する範囲。領域の大きさを単位とします (1: 領域全体、これより小さい値: ストロークの近くのみ)</translation>
    </message>
    <message>
        <source>Photo&apos;s light:</source>
        <translation>写真の陰影:</translation>
    </message>
    <message>
        <source>How much of the photo&apos;s own light and shadow shows on the texture (0: pasted flat, like a sticker; 100: all of it)</source>
        <translation>写真自体の光と影をテクスチャにどれだけ反映するか (0: シールのように平らに貼る、100: すべて反映)</translation>
    </message>
    <message>
        <source>Part</source>
        <translation>パーツ</translation>
    </message>
    <message>
        <source>Gap</source>
        <translation>段差</translation>
    </message>
    <message>
        <source>Far side</source>
        <translation>奥側</translation>
    </message>
    <message>
        <source>Delete Part</source>
        <translation>パーツを削除</translation>
    </message>
    <message>
        <source>Delete the selected split, stroke or placement</source>
        <translation>選択した分割線、ストローク、配置を削除します</translation>
    </message>
    <message>
        <source>no texture</source>
        <translation>テクスチャなし</translation>
    </message>
    <message>
        <source>Region &quot;%1&quot;: %2, opacity %3%</source>
        <translation>領域「%1」: %2、不透明度 %3%</translation>
    </message>
    <message>
        <source>None</source>
        <translation>なし</translation>
    </message>
    <message>
        <source>Subregions (%1)</source>
        <translation>部分領域 (%1)</translation>
    </message>
    <message>
        <source>Subregion %1 (%2 px)</source>
        <translation>部分領域 %1 (%2 px)</translation>
    </message>
    <message>
        <source>Subregion %1: %2 pixels</source>
        <translation>部分領域 %1: %2 ピクセル</translation>
    </message>
    <message>
        <source>Splits (%1)</source>
        <translation>分割線 (%1)</translation>
    </message>
    <message>
        <source>Split %1</source>
        <translation>分割線 %1</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Depth distance between the two sides of the split, in image pixels</source>
        <translation>分割線の両側の奥行きの差 (画像のピクセル単位)</translation>
    </message>
    <message>
        <source>Not set</source>
        <translation>未設定</translation>
    </message>
    <message>
        <source>Side 1</source>
        <translation>側 1</translation>
    </message>
    <message>
        <source>Side 2</source>
        <translation>側 2</translation>
    </message>
    <message>
        <source>At (%1, %2)</source>
        <translation>(%1, %2) の位置</translation>
    </message>
    <message>
        <source>Which side of the split lies behind (further from the viewer); used when the gap is above 0. Shift-click a side with the Split tool to mark it on the canvas.</source>
        <translation>分割線のどちら側が奥 (見る人から遠い側) にあるか。段差が 0 より大きいときに使われます。分割ツールで片側を Shift+クリックすると、キャンバス上で指定できます。</translation>
    </message>
    <message>
        <source>Normal strokes (%1)</source>
        <translation>法線ストローク (%1)</translation>
    </message>
    <message>
        <source>Stroke %1 (convex)</source>
        <translation>ストローク %1 (凸)</translation>
    </message>
    <message>
        <source>Stroke %1 (concave)</source>
        <translation>ストローク %1 (凹)</translation>
    </message>
    <message>
        <source>Placements (%1)</source>
        <translation>配置 (%1)</translation>
    </message>
    <message>
        <source>convex</source>
        <translation>凸</translation>
    </message>
    <message>
        <source>concave</source>
        <translation>凹</translation>
    </message>
    <message>
        <source>all subregions</source>
        <translation>全部分領域</translation>
    </message>
    <message>
        <source>subregion %1</source>
        <translation>部分領域 %1</translation>
    </message>
    <message>
        <source>seed outside the region</source>
        <translation>起点が領域の外</translation>
    </message>
    <message>
        <source>Placement %1 (%2)</source>
        <translation>配置 %1 (%2)</translation>
    </message>
    <message>
        <source>Placement %1: %2 palette, %3</source>
        <translation>配置 %1: %2のパレット、%3</translation>
    </message>
    <message>
        <source>Neither side of this split is inside the region, so it cannot have a gap.</source>
        <translation>この分割線はどちらの側も領域の内側にないため、段差を付けられません。</translation>
    </message>
    <message>
        <source>%1 is behind. To put the other side behind, choose it under Far side, or Shift-click it with the Split tool.</source>
        <translation>%1が奥になりました。反対側を奥にするには、「奥側」で選ぶか、分割ツールで Shift+クリックしてください。</translation>
    </message>
    <message>
        <source>That side of the split is outside the region.</source>
        <translation>分割線のその側は領域の外にあります。</translation>
    </message>
</context>
<context>
    <name>ts::SelectTool</name>
    <message>
        <source>Select/Edit</source>
        <translation>選択/編集</translation>
    </message>
    <message>
        <source>Select: click a stroke, split, point or subregion; drag to move it; Delete removes it.</source>
        <translation>選択: ストローク、分割線、点、部分領域をクリックして選択し、ドラッグで移動します。Delete キーで削除します。</translation>
    </message>
</context>
<context>
    <name>ts::ShapePalettes</name>
    <message>
        <source>Draw the partner path on one of the two palettes.</source>
        <translation>2 つのパレットのどちらかに、対応するパスを描いてください。</translation>
    </message>
    <message>
        <source>Select a region (or draw one with the Silhouette tool) to place it on a palette.</source>
        <translation>パレットに配置する領域を選択してください (またはシルエットツールで描いてください)。</translation>
    </message>
    <message>
        <source>Placed. Drag inside the outline to move it, the square to scale it, the circle to rotate it.</source>
        <translation>配置しました。輪郭の内側をドラッグで移動、四角で拡大・縮小、円で回転します。</translation>
    </message>
    <message>
        <source>Convex palette: normal (%1, %2, %3)</source>
        <translation>凸のパレット: 法線 (%1, %2, %3)</translation>
    </message>
    <message>
        <source>Concave palette: normal (%1, %2, %3)</source>
        <translation>凹のパレット: 法線 (%1, %2, %3)</translation>
    </message>
    <message>
        <source>Normal stroke %1 added. Draw the next one on the canvas.</source>
        <translation>法線ストローク %1 を追加しました。次のストロークをキャンバスに描いてください。</translation>
    </message>
    <message>
        <source>Normal stroke cancelled.</source>
        <translation>法線ストロークをキャンセルしました。</translation>
    </message>
    <message>
        <source>Convex (bump)</source>
        <translation>凸 (ふくらみ)</translation>
    </message>
    <message>
        <source>Concave (dent)</source>
        <translation>凹 (へこみ)</translation>
    </message>
    <message>
        <source>Draw the partner of stroke %1 on a palette</source>
        <translation>ストローク %1 に対応するパスをパレットに描いてください</translation>
    </message>
    <message>
        <source>Click a palette to place &quot;%1&quot;</source>
        <translation>パレットをクリックして「%1」を配置します</translation>
    </message>
    <message>
        <source>Drag to move, square: scale, circle: rotate</source>
        <translation>ドラッグで移動、四角: 拡大・縮小、円: 回転</translation>
    </message>
</context>
<context>
    <name>ts::SilhouetteTool</name>
    <message>
        <source>Finding the photo&apos;s edges for magnetic outlines: this line is drawn freely.</source>
        <translation>マグネット輪郭のために写真のエッジを検出中です。この線は自由に描かれます。</translation>
    </message>
    <message>
        <source>Silhouette</source>
        <translation>シルエット</translation>
    </message>
    <message>
        <source>Silhouette: the line follows the photo&apos;s edges. Click to add an anchor (Ctrl: a straight segment); click the first anchor, double-click or press Enter to close. Backspace removes the last anchor, Esc cancels.</source>
        <translation>シルエット: 線は写真のエッジに沿います。クリックでアンカーを追加 (Ctrl: 直線)。最初のアンカーをクリックするか、ダブルクリックまたは Enter キーで閉じます。Backspace キーで最後のアンカーを削除、Esc キーでキャンセルします。</translation>
    </message>
    <message>
        <source>Silhouette: click the next point; click the first point, double-click or press Enter to close it. Backspace removes a point, Esc cancels.</source>
        <translation>シルエット: 次の点をクリックします。最初の点をクリックするか、ダブルクリックまたは Enter キーで閉じます。Backspace キーで点を削除、Esc キーでキャンセルします。</translation>
    </message>
    <message>
        <source>Silhouette: click around an object, or drag around it: the outline follows its edges (Tools ▸ Magnetic Outlines turns that off). Drag a point of the selected region to move it.</source>
        <translation>シルエット: 物体の周りをクリックするか、周りをドラッグします。輪郭はエッジに沿います (ツール ▸ マグネット輪郭でオフ)。選択した領域の点はドラッグで移動できます。</translation>
    </message>
    <message>
        <source>Silhouette: drag around an object to outline it, or click point by point. Drag a point of the selected region to move it.</source>
        <translation>シルエット: 物体の周りをドラッグして輪郭を描くか、1 点ずつクリックします。選択した領域の点はドラッグで移動できます。</translation>
    </message>
    <message>
        <source>The outline is kept inside the image: points outside it move to its edge.</source>
        <translation>輪郭は画像の内側に収めます。外にある点は画像の端に移動します。</translation>
    </message>
    <message>
        <source>First anchor placed: move along the object&apos;s edge and click again; Esc cancels.</source>
        <translation>最初のアンカーを置きました。物体のエッジに沿って動かし、もう一度クリックします。Esc キーでキャンセルします。</translation>
    </message>
    <message>
        <source>First point placed: click the next point around the object; Esc cancels.</source>
        <translation>最初の点を置きました。物体の周りの次の点をクリックします。Esc キーでキャンセルします。</translation>
    </message>
    <message>
        <source>Silhouette cancelled.</source>
        <translation>シルエットをキャンセルしました。</translation>
    </message>
    <message>
        <source>Open a photo first (File ▸ New from Image).</source>
        <translation>先に写真を開いてください (ファイル ▸ 画像から新規作成)。</translation>
    </message>
    <message>
        <source>The outline is too small to make a region; drag around the object.</source>
        <translation>輪郭が小さすぎて領域を作れません。物体の周りをドラッグしてください。</translation>
    </message>
    <message>
        <source>A silhouette needs at least three points around an area.</source>
        <translation>シルエットには、範囲を囲む少なくとも 3 つの点が必要です。</translation>
    </message>
    <message numerus="yes">
        <source>The outline holds only %n pixel(s), too few for a region: draw around the object.</source>
        <translation>
            <numerusform>輪郭の中は %n ピクセルしかなく、領域には少なすぎます。物体の周りを囲んで描いてください。</numerusform>
        </translation>
    </message>
    <message>
        <source>Region %1</source>
        <translation>領域 %1</translation>
    </message>
    <message numerus="yes">
        <source>Added &quot;%1&quot; (%n pixel(s)). Next: split it (X), place it on a palette, or draw normal strokes (B).</source>
        <translation>
            <numerusform>「%1」を追加しました (%n ピクセル)。次は、分割する (X)、パレットに配置する、または法線ストロークを描きます (B)。</numerusform>
        </translation>
    </message>
    <message>
        <source>Points outside the image were moved to its edge. </source>
        <translation>画像の外にある点は端に移動しました。</translation>
    </message>
</context>
<context>
    <name>ts::SplitTool</name>
    <message>
        <source>Split</source>
        <translation>分割</translation>
    </message>
    <message>
        <source>Split: click or drag across the region; the stroke follows the photo&apos;s edges (Ctrl: a straight segment). Double-click or Enter ends it. Shift-click the side that lies behind to mark it far.</source>
        <translation>分割: 領域を横切るようにクリックまたはドラッグします。線は写真のエッジに沿います (Ctrl: 直線)。ダブルクリックか Enter キーで終了します。奥にある側を Shift+クリックすると奥側に指定します。</translation>
    </message>
    <message>
        <source>Split: drag a stroke across the region (or click points, Enter to end). Shift-click the side that lies behind to mark it far.</source>
        <translation>分割: 領域を横切るように線をドラッグします (または点をクリックし、Enter キーで終了)。奥にある側を Shift+クリックすると奥側に指定します。</translation>
    </message>
    <message>
        <source>Split cancelled.</source>
        <translation>分割をキャンセルしました。</translation>
    </message>
    <message>
        <source>The split lies outside the image.</source>
        <translation>分割線が画像の外にあります。</translation>
    </message>
    <message>
        <source>A split needs a stroke: drag across the region.</source>
        <translation>分割には線が必要です。領域を横切るようにドラッグしてください。</translation>
    </message>
    <message>
        <source>The split does not cross any region: draw it across a region&apos;s outline.</source>
        <translation>分割線がどの領域も横切っていません。領域の輪郭を横切るように描いてください。</translation>
    </message>
    <message numerus="yes">
        <source>&quot;%1&quot; now has %n subregion(s). Set the split&apos;s gap in the Regions panel; Shift-click the side that lies behind.</source>
        <translation>
            <numerusform>「%1」の部分領域は %n 個になりました。分割線の段差は「領域」パネルで設定し、奥にある側を Shift+クリックしてください。</numerusform>
        </translation>
    </message>
    <message>
        <source>The split does not cut &quot;%1&quot; apart: it makes a crease.</source>
        <translation>分割線は「%1」を切り離さず、折り目になります。</translation>
    </message>
    <message>
        <source>The part outside the image was cut off. </source>
        <translation>画像の外の部分は切り取りました。</translation>
    </message>
    <message>
        <source>Select a region with a split first, then Shift-click its far side.</source>
        <translation>先に分割線のある領域を選択してから、奥側を Shift+クリックしてください。</translation>
    </message>
    <message>
        <source>Shift-click inside the region, on the side of the split that lies behind.</source>
        <translation>領域の内側の、分割線の奥にある側を Shift+クリックしてください。</translation>
    </message>
    <message>
        <source>Marked the far side of split %1.</source>
        <translation>分割線 %1 の奥側を指定しました。</translation>
    </message>
    <message>
        <source>Marked the far side of split %1; its gap is now %2 px (change it in the Regions panel).</source>
        <translation>分割線 %1 の奥側を指定しました。段差は %2 px です (「領域」パネルで変更できます)。</translation>
    </message>
</context>
<context>
    <name>ts::TexturePanel</name>
    <message>
        <source>Texture point (%1, %2) chosen: now click the point of the region that should show it.</source>
        <translation>テクスチャの点 (%1, %2) を選びました。次に、その点を表示したい領域の点をクリックしてください。</translation>
    </message>
    <message>
        <source>Import…</source>
        <translation>読み込み…</translation>
    </message>
    <message>
        <source>Use</source>
        <translation>使用</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>削除</translation>
    </message>
    <message>
        <source>Paste the selected texture on the selected region</source>
        <translation>選択したテクスチャを選択した領域に貼り付けます</translation>
    </message>
    <message>
        <source>Add an image file as a texture</source>
        <translation>画像ファイルをテクスチャとして追加します</translation>
    </message>
    <message>
        <source>Remove the texture from the project (only when no region uses it)</source>
        <translation>テクスチャをプロジェクトから削除します (どの領域も使っていない場合のみ)</translation>
    </message>
    <message>
        <source>Pinpoint: click a point of the texture, then the point of the region that should show it.</source>
        <translation>ピンポイント: テクスチャの点をクリックし、次にその点を表示したい領域の点をクリックします。</translation>
    </message>
    <message>
        <source>%1 (%2 × %3)</source>
        <translation>%1 (%2 × %3)</translation>
    </message>
    <message>
        <source>%1 (built-in)</source>
        <translation>%1 (標準)</translation>
    </message>
    <message>
        <source>Built-in sample: %1</source>
        <translation>標準サンプル: %1</translation>
    </message>
    <message>
        <source>Import Textures</source>
        <translation>テクスチャの読み込み</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.tif *.tiff *.exr *.bmp *.webp *.tga *.hdr);;All files (*)</source>
        <translation>画像 (*.png *.jpg *.jpeg *.tif *.tiff *.exr *.bmp *.webp *.tga *.hdr);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>Could not import the texture. %1</source>
        <translation>テクスチャを読み込めませんでした。%1</translation>
    </message>
    <message>
        <source>The texture &quot;%1&quot; is in use; paste another texture on its regions first.</source>
        <translation>テクスチャ「%1」は使用中です。先にそれを使っている領域に別のテクスチャを貼り付けてください。</translation>
    </message>
</context>
<context>
    <name>ts::TexturePointView</name>
    <message>
        <source>Select a texture</source>
        <translation>テクスチャを選択してください</translation>
    </message>
</context>
<context>
    <name>ts::TextureTool</name>
    <message>
        <source>Texture</source>
        <translation>テクスチャ</translation>
    </message>
    <message>
        <source>Pinpoint: click the point of the region that should show the chosen texture point (Esc cancels).</source>
        <translation>ピンポイント: 選んだテクスチャの点を表示したい領域の点をクリックします (Esc キーでキャンセル)。</translation>
    </message>
    <message>
        <source>Texture: select a region with a texture (paste one from the Textures panel) to move, rotate and scale it.</source>
        <translation>テクスチャ: テクスチャのある領域を選択すると (「テクスチャ」パネルから貼り付けます)、移動・回転・拡大縮小できます。</translation>
    </message>
    <message>
        <source>Texture: drag inside the region to move the pin; drag the round knob to rotate (Shift: 15° steps), the square to scale. Ctrl+drag rotates, Alt+drag or Ctrl+Shift+drag scales, Ctrl+wheel scales, Shift+wheel rotates.</source>
        <translation>テクスチャ: 領域の内側をドラッグしてピンを移動、丸いつまみをドラッグして回転 (Shift: 15° 単位)、四角で拡大・縮小します。Ctrl+ドラッグで回転、Alt+ドラッグまたは Ctrl+Shift+ドラッグで拡大・縮小、Ctrl+ホイールで拡大・縮小、Shift+ホイールで回転します。</translation>
    </message>
    <message>
        <source>Click inside a region to pin the texture there.</source>
        <translation>領域の内側をクリックして、そこにテクスチャをピン留めします。</translation>
    </message>
    <message>
        <source>This region has no texture yet: paste one from the Textures panel.</source>
        <translation>この領域にはまだテクスチャがありません。「テクスチャ」パネルから貼り付けてください。</translation>
    </message>
    <message>
        <source>Pinpoint cancelled.</source>
        <translation>ピンポイントをキャンセルしました。</translation>
    </message>
    <message>
        <source>%1° (15° steps)</source>
        <translation>%1° (15° 単位)</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>scale %1</source>
        <translation>倍率 %1</translation>
    </message>
    <message>
        <source>pin (%1, %2)</source>
        <translation>ピン (%1, %2)</translation>
    </message>
</context>
<context>
    <name>ts::TextureTransformPanel</name>
    <message>
        <source>Pin (image)</source>
        <translation>ピン (画像)</translation>
    </message>
    <message>
        <source>Pin (texture)</source>
        <translation>ピン (テクスチャ)</translation>
    </message>
    <message>
        <source>Tile size</source>
        <translation>タイルサイズ</translation>
    </message>
    <message>
        <source>Rotation</source>
        <translation>回転</translation>
    </message>
    <message>
        <source>Wrap</source>
        <translation>端の処理</translation>
    </message>
    <message>
        <source>Mapping</source>
        <translation>マッピング</translation>
    </message>
    <message>
        <source>x of the image point that shows the pinned texture point, in image pixels</source>
        <translation>ピン留めしたテクスチャの点を表示する画像上の点の x (画像のピクセル単位)</translation>
    </message>
    <message>
        <source>y of the image point that shows the pinned texture point, in image pixels</source>
        <translation>ピン留めしたテクスチャの点を表示する画像上の点の y (画像のピクセル単位)</translation>
    </message>
    <message>
        <source>s of the texture point shown at the pin, in texture pixels</source>
        <translation>ピンの位置に表示されるテクスチャの点の s (テクスチャのピクセル単位)</translation>
    </message>
    <message>
        <source>t of the texture point shown at the pin, in texture pixels</source>
        <translation>ピンの位置に表示されるテクスチャの点の t (テクスチャのピクセル単位)</translation>
    </message>
    <message>
        <source>How wide one tile of the texture is on the object where it faces you, in image pixels</source>
        <translation>物体がこちらを向いている所での、テクスチャ 1 タイル分の幅 (画像のピクセル単位)</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Counter-clockwise turn of the texture about the pin</source>
        <translation>ピンを中心としたテクスチャの反時計回りの回転</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Repeat</source>
        <translation>繰り返し</translation>
    </message>
    <message>
        <source>Mirror</source>
        <translation>ミラー</translation>
    </message>
    <message>
        <source>Clamp</source>
        <translation>端を延長</translation>
    </message>
    <message>
        <source>Propagate from the pin</source>
        <translation>ピンから伝播</translation>
    </message>
    <message>
        <source>Global (least squares)</source>
        <translation>全体 (最小二乗法)</translation>
    </message>
    <message>
        <source>Propagate: the paper&apos;s method, spreading from the pin. Global: all pixels at once, so that the error does not pile up far from the pin.</source>
        <translation>伝播: 論文の方法で、ピンから広げていきます。全体: すべてのピクセルを一度に解くため、ピンから遠い所でも誤差が積み重なりません。</translation>
    </message>
    <message>
        <source>Select a region with a texture to set its pin, scale and rotation here.</source>
        <translation>テクスチャのある領域を選択すると、ここでピン、倍率、回転を設定できます。</translation>
    </message>
    <message>
        <source>%1 has no texture: paste one from the Textures panel.</source>
        <translation>%1 にはテクスチャがありません。「テクスチャ」パネルから貼り付けてください。</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; on %2</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; (%2)</translation>
    </message>
    <message>
        <source>The pin must be inside the region.</source>
        <translation>ピンは領域の内側に置く必要があります。</translation>
    </message>
</context>
<context>
    <name>ts::WelcomePage</name>
    <message>
        <source>Welcome to TexSketch</source>
        <translation>TexSketch へようこそ</translation>
    </message>
    <message>
        <source>Paste a texture onto an object in a photo so that it follows the object&apos;s shape. Or drop a photo anywhere on this window.</source>
        <translation>写真の中の物体に、その形に沿うようにテクスチャを貼り付けます。写真をこのウィンドウのどこかにドロップしても始められます。</translation>
    </message>
    <message>
        <source>1. Outline</source>
        <translation>1. 輪郭</translation>
    </message>
    <message>
        <source>Draw around the object with the Silhouette tool (S).</source>
        <translation>シルエットツール (S) で物体の周りをなぞります。</translation>
    </message>
    <message>
        <source>2. Shape</source>
        <translation>2. 形状</translation>
    </message>
    <message>
        <source>Place the outline on a shape palette, and add normal strokes (B) where it bends.</source>
        <translation>輪郭を形状パレットに配置し、曲がっている所に法線ストローク (B) を加えます。</translation>
    </message>
    <message>
        <source>3. Texture</source>
        <translation>3. テクスチャ</translation>
    </message>
    <message>
        <source>Drop a texture on it, then move, turn and size it with the Texture tool (T).</source>
        <translation>テクスチャをドロップし、テクスチャツール (T) で移動、回転、拡大縮小します。</translation>
    </message>
    <message>
        <source>Open the Demo</source>
        <translation>デモを開く</translation>
    </message>
    <message>
        <source>A photo with a ball and a can, outlined and shaped, to try each tool on</source>
        <translation>輪郭と形状を付けたボールと缶の写真です。各ツールを試せます</translation>
    </message>
    <message>
        <source>Start from the Demo Photo</source>
        <translation>デモの写真から始める</translation>
    </message>
    <message>
        <source>The demo&apos;s photo alone, to follow the user guide step by step</source>
        <translation>デモの写真だけを開きます。ユーザーガイドを一歩ずつ進めるときに</translation>
    </message>
    <message>
        <source>New from Image…</source>
        <translation>画像から新規作成…</translation>
    </message>
    <message>
        <source>Open Project…</source>
        <translation>プロジェクトを開く…</translation>
    </message>
    <message>
        <source>Recent</source>
        <translation>最近使ったファイル</translation>
    </message>
    <message>
        <source>Projects and photos you open will be listed here.</source>
        <translation>開いたプロジェクトや写真がここに表示されます。</translation>
    </message>
</context>
</TS>
