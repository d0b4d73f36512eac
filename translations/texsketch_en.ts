<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US" sourcelanguage="en">
<context>
    <name>ts::SilhouetteTool</name>
    <message numerus="yes">
        <source>The outline holds only %n pixel(s), too few for a region: draw around the object.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Added &quot;%1&quot; (%n pixel(s)). Next: split it (X), place it on a palette, or draw normal strokes (B).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ts::SplitTool</name>
    <message numerus="yes">
        <source>&quot;%1&quot; now has %n subregion(s). Set the split&apos;s gap in the Regions panel; Shift-click the side that lies behind.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
</TS>
