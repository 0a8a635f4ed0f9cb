<world><group><models>
    <model file="a.3d">
</models></group></world>