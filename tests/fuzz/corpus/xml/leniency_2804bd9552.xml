<world><group><models>
    <model file="a.3d" lines="true"><color R="0" G="128" B="255" /></model>
    <model file="b.3d"><color><diffuse R="255" G="0" B="0" /></color></model>
</models></group></world>