<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US" sourcelanguage="en">
<context>
    <name>ts::SilhouetteTool</name>
    <message numerus="yes">
        <source>The outline holds only %n pixel(s), too few for a region: draw around the object.</source>
        <translation>
            <numerusform>The outline holds only %n pixel, too few for a region: draw around the object.</numerusform>
            <numerusform>The outline holds only %n pixels, too few for a region: draw around the object.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Added &quot;%1&quot; (%n pixel(s)). Next: split it (X), place it on a palette, or draw normal strokes (B).</source>
        <translation>
            <numerusform>Added &quot;%1&quot; (%n pixel). Next: split it (X), place it on a palette, or draw normal strokes (B).</numerusform>
            <numerusform>Added &quot;%1&quot; (%n pixels). Next: split it (X), place it on a palette, or draw normal strokes (B).</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ts::SplitTool</name>
    <message numerus="yes">
        <source>&quot;%1&quot; now has %n subregion(s). Set the split&apos;s gap in the Regions panel; Shift-click the side that lies behind.</source>
        <translation>
            <numerusform>&quot;%1&quot; now has %n subregion. Set the split&apos;s gap in the Regions panel; Shift-click the side that lies behind.</numerusform>
            <numerusform>&quot;%1&quot; now has %n subregions. Set the split&apos;s gap in the Regions panel; Shift-click the side that lies behind.</numerusform>
        </translation>
    </message>
</context>
</TS>
