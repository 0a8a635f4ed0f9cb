<world><group><transform>
    <rotate angle="90" x="0" y="0" z="0" />
    <translate x="1" />
</transform><models><model file="a.3d" /></models></group></world>