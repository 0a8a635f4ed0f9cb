<world><lights><light type="point" posX="5" /></lights><group><models>
    <model file="a.3d" />
    <texture file="earth.png" />
    <color><diffuse R="10" G="20" B="30" /></color>
    <model file="b.3d" />
</models></group></world>