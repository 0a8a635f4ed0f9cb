<world><group><models><model file="a.3d"><color>
    <emissive R="762" G="0" B="255" />
</color></model></models></group></world>