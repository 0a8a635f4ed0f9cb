<world><group><transform>
    <translate time="4"><point x="1" /><point z="1" /><point x="-1" /><point z="-1" /></translate>
</transform><models><model file="a.3d" /></models></group></world>