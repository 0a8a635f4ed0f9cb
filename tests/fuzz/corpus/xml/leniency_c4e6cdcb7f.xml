<world><group><transform>
    <rotate time="-8" y="1" />
    <translate x="1" />
</transform><models><model file="a.3d" /></models></group></world>