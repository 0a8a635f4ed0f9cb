<world><lights>
    <light type="point" posY="3" r="255" g="128" b="0" constant="0.5" linear="0.25" quadratic="0.125" />
    <light type="directional" dirY="1"><diffuse R="0" G="0" B="255" /><ambient R="51" G="51" B="51" /></light>
</lights><group><models><model file="a.3d" /></models></group></world>