<world><group><transform>
    <translate x="2" y="" z="3" />
</transform><models><model file="a.3d" /></models></group></world>